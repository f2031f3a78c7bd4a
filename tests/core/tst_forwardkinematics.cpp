// SPDX-License-Identifier: GPL-3.0-or-later
// Forward kinematics against Blender's importer, bone-length invariants and
// hand-built rotations for every channel order.
#include "analysis/forwardkinematics.h"
#include "io/takereader.h"

#include "analysistesthelpers.h"

#include <Eigen/Geometry>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

QString bvhFor(const QString &referenceBase)
{
    const QString inBvh = kData + QStringLiteral("/bvh/") + referenceBase + QStringLiteral(".bvh");
    if (QFile::exists(inBvh))
        return inBvh;
    return kData + QStringLiteral("/cmu/bvh/") + referenceBase + QStringLiteral(".bvh");
}

Eigen::Matrix3d axisRotation(Channel c, double degrees)
{
    const double a = degrees * M_PI / 180.0;
    switch (channelAxis(c)) {
    case 0: return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case 1: return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    default: return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
}

/** A root (6 channels, rotations in `order`) with a child joint and an End Site. */
Skeleton twoJoints(const std::vector<Channel> &order)
{
    std::vector<Joint> joints(3);
    joints[0].name = QStringLiteral("Root");
    joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    joints[0].channels.insert(joints[0].channels.end(), order.begin(), order.end());
    joints[1].name = QStringLiteral("Child");
    joints[1].parent = 0;
    joints[1].offset = Eigen::Vector3d(1.0, 2.0, 3.0);
    joints[1].channels = order;
    joints[2].name = QStringLiteral("Child_End");
    joints[2].parent = 1;
    joints[2].offset = Eigen::Vector3d(0.0, 4.0, -1.0);
    joints[2].isEndSite = true;
    return Skeleton(joints);
}

} // namespace

class TestForwardKinematics : public QObject {
    Q_OBJECT
private slots:
    void sixOrdersAgainstAngleAxis_data()
    {
        QTest::addColumn<std::vector<Channel>>("order");
        const Channel X = Channel::Xrotation, Y = Channel::Yrotation, Z = Channel::Zrotation;
        QTest::newRow("XYZ") << std::vector<Channel>{X, Y, Z};
        QTest::newRow("XZY") << std::vector<Channel>{X, Z, Y};
        QTest::newRow("YXZ") << std::vector<Channel>{Y, X, Z};
        QTest::newRow("YZX") << std::vector<Channel>{Y, Z, X};
        QTest::newRow("ZXY") << std::vector<Channel>{Z, X, Y};
        QTest::newRow("ZYX") << std::vector<Channel>{Z, Y, X};
    }
    void sixOrdersAgainstAngleAxis()
    {
        QFETCH(std::vector<Channel>, order);
        const Skeleton s = twoJoints(order);
        ForwardKinematics fk(s);
        // Row: root position, root angles (in `order`), child angles (in `order`).
        const float row[] = {10, -5, 2, 30, -50, 70, -20, 45, 110};
        // Independent construction: product of axis-angle rotations in the listed order.
        Eigen::Matrix3d r0 = Eigen::Matrix3d::Identity(), r1 = Eigen::Matrix3d::Identity();
        for (int k = 0; k < 3; ++k) {
            r0 = r0 * axisRotation(order[size_t(k)], row[3 + k]);
            r1 = r1 * axisRotation(order[size_t(k)], row[6 + k]);
        }
        const Eigen::Vector3d root(10, -5, 2);
        const Eigen::Vector3d child = root + r0 * Eigen::Vector3d(1, 2, 3);
        const Eigen::Vector3d end = child + r0 * r1 * Eigen::Vector3d(0, 4, -1);
        Eigen::Vector3d out[3];
        fk.pose(row, out);
        QVERIFY((out[0] - root).norm() < 1e-9);
        QVERIFY2((out[1] - child).norm() < 1e-5, qPrintable(QString::number((out[1] - child).norm())));
        QVERIFY2((out[2] - end).norm() < 1e-5, qPrintable(QString::number((out[2] - end).norm())));
        Eigen::Vector3f outf[3];
        fk.pose(row, outf);
        QVERIFY((outf[2].cast<double>() - end).norm() < 1e-4);
    }

    void handComputedZXY()
    {
        // ZXY with Z = 90, X = 90, Y = 0: Rz(90) * Rx(90) maps the offset (0, 1, 0)
        // first by Rx(90) to (0, 0, 1), then Rz(90) leaves it at (0, 0, 1).
        // And (1, 0, 0) -> Rx: (1, 0, 0) -> Rz(90): (0, 1, 0).
        const Channel X = Channel::Xrotation, Y = Channel::Yrotation, Z = Channel::Zrotation;
        std::vector<Joint> joints(3);
        joints[0].name = QStringLiteral("Root");
        joints[0].channels = {Z, X, Y};
        joints[1].name = QStringLiteral("Up");
        joints[1].parent = 0;
        joints[1].offset = Eigen::Vector3d(0, 1, 0);
        joints[1].isEndSite = true;
        joints[2].name = QStringLiteral("Side");
        joints[2].parent = 0;
        joints[2].offset = Eigen::Vector3d(1, 0, 0);
        joints[2].isEndSite = true;
        ForwardKinematics fk{Skeleton(joints)};
        const float row[] = {90, 90, 0};
        Eigen::Vector3d out[3];
        fk.pose(row, out);
        QVERIFY(out[0].norm() < 1e-12); // root without position channels sits at its offset
        QVERIFY((out[1] - Eigen::Vector3d(0, 0, 1)).norm() < 1e-6);
        QVERIFY((out[2] - Eigen::Vector3d(0, 1, 0)).norm() < 1e-6);
    }

    void positionChannelsReplaceOffsetComponents()
    {
        // A non-root joint with only Yposition: x and z come from the offset.
        std::vector<Joint> joints(2);
        joints[0].name = QStringLiteral("Root");
        joints[0].offset = Eigen::Vector3d(7, 8, 9);
        joints[0].channels = {Channel::Zposition};
        joints[1].name = QStringLiteral("Child");
        joints[1].parent = 0;
        joints[1].offset = Eigen::Vector3d(1, 2, 3);
        joints[1].channels = {Channel::Yposition, Channel::Xrotation};
        ForwardKinematics fk{Skeleton(joints)};
        const float row[] = {-4, 10, 0};
        Eigen::Vector3d out[2];
        fk.pose(row, out);
        QVERIFY((out[0] - Eigen::Vector3d(7, 8, -4)).norm() < 1e-9);
        QVERIFY((out[1] - Eigen::Vector3d(8, 18, -1)).norm() < 1e-9);
    }

    void subsetEvaluatesAncestors()
    {
        const Skeleton s = testing::makeTPoseHumanoid();
        std::vector<float> row(size_t(s.channelCount()), 0.0f);
        for (size_t i = 0; i < row.size(); ++i)
            row[i] = float(int(i * 37 % 61) - 30);
        std::vector<Eigen::Vector3f> all(size_t(s.jointCount())), some(size_t(s.jointCount()), Eigen::Vector3f::Zero());
        ForwardKinematics(s).pose(row.data(), all.data());
        const int hand = s.indexOf(QStringLiteral("LeftHand"));
        ForwardKinematics(s, {hand}).pose(row.data(), some.data());
        QVERIFY((all[size_t(hand)] - some[size_t(hand)]).norm() < 1e-5f);
        QCOMPARE(some[size_t(s.indexOf(QStringLiteral("RightHand")))], Eigen::Vector3f(Eigen::Vector3f::Zero()));
    }

    void matchesBlender_data()
    {
        QTest::addColumn<QString>("reference");
        const QStringList files = QDir(kData + QStringLiteral("/reference/fk")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QCOMPARE(files.size(), 10);
        for (const QString &f : files)
            QTest::newRow(qPrintable(f)) << f;
    }
    void matchesBlender()
    {
        QFETCH(QString, reference);
        QFile file(kData + QStringLiteral("/reference/fk/") + reference);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        const QString base = reference.chopped(5);
        Take take;
        LoadError error;
        QVERIFY2(BvhReader::readFile(bvhFor(base), take, error), qPrintable(error.toString()));
        ForwardKinematics fk(take.skeleton);
        std::vector<Eigen::Vector3d> pos(size_t(take.skeleton.jointCount()));
        const QJsonObject frames = json.value(QStringLiteral("frames")).toObject();
        QVERIFY(!frames.isEmpty());
        int compared = 0;
        double worst = 0;
        for (auto it = frames.begin(); it != frames.end(); ++it) {
            const int frame = it.key().toInt();
            QVERIFY(frame >= 0 && frame < take.motion.frameCount());
            fk.pose(take.motion.row(frame), pos.data());
            const QJsonObject joints = it.value().toObject();
            for (auto j = joints.begin(); j != joints.end(); ++j) {
                const int index = take.skeleton.indexOf(j.key());
                QVERIFY2(index >= 0, qPrintable(j.key()));
                const QJsonArray p = j.value().toArray();
                const Eigen::Vector3d expected(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
                const double d = (pos[size_t(index)] - expected).cwiseAbs().maxCoeff();
                worst = std::max(worst, d);
                QVERIFY2(d < 1e-3, qPrintable(QStringLiteral("frame %1 joint %2 off by %3").arg(frame).arg(j.key()).arg(d)));
                ++compared;
            }
        }
        QVERIFY(compared >= take.skeleton.animatedJointCount());
        qInfo("%s: %d joint positions, worst %.2g", qPrintable(base), compared, worst);
    }

    void boneLengthsAreConstant_data()
    {
        QTest::addColumn<QString>("path");
        QTest::newRow("14_20") << kData + QStringLiteral("/cmu/bvh/14_20.bvh");
        QTest::newRow("sfu") << kData + QStringLiteral("/bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh");
        QTest::newRow("mixamo") << kData + QStringLiteral("/bvh/mixamo_style__bvh-python_test_freebvh.bvh");
    }
    void boneLengthsAreConstant()
    {
        QFETCH(QString, path);
        Take take;
        LoadError error;
        QVERIFY2(BvhReader::readFile(path, take, error), qPrintable(error.toString()));
        const Skeleton &s = take.skeleton;
        ForwardKinematics fk(s);
        std::vector<Eigen::Vector3d> pos(size_t(s.jointCount()));
        double worst = 0;
        for (int f = 0; f < take.motion.frameCount(); ++f) {
            fk.pose(take.motion.row(f), pos.data());
            for (int j = 0; j < s.jointCount(); ++j) {
                const Joint &joint = s.joint(j);
                if (joint.parent < 0)
                    continue;
                // Joints with position channels move away from their offset by design.
                bool hasPosition = false;
                for (Channel c : joint.channels)
                    hasPosition = hasPosition || !isRotation(c);
                if (hasPosition)
                    continue;
                const double len = (pos[size_t(j)] - pos[size_t(joint.parent)]).norm();
                worst = std::max(worst, std::abs(len - joint.offset.norm()) / std::max(1.0, joint.offset.norm()));
            }
        }
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    }

    void allPositionsMatchesPose()
    {
        Take take;
        LoadError error;
        QVERIFY(BvhReader::readFile(kData + QStringLiteral("/bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh"), take, error));
        ForwardKinematics fk(take.skeleton);
        const std::vector<float> all = fk.allPositions(take.motion);
        const size_t jc = size_t(take.skeleton.jointCount());
        QCOMPARE(all.size(), size_t(take.motion.frameCount()) * jc * 3);
        std::vector<Eigen::Vector3f> pos(jc);
        const int frame = take.motion.frameCount() - 1;
        fk.pose(take.motion.row(frame), pos.data());
        for (size_t j = 0; j < jc; ++j)
            for (int a = 0; a < 3; ++a)
                QCOMPARE(all[(size_t(frame) * jc + j) * 3 + size_t(a)], pos[j][a]);
    }
};

QTEST_GUILESS_MAIN(TestForwardKinematics)
#include "tst_forwardkinematics.moc"
