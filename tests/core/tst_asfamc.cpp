// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the CMU ASF/AMC reader: the conversion into BVH-style joints is checked
// against an independent Acclaim forward kinematics written here from the ASF
// spec (bone frames W_b = W_parent * C_parent^-1 * C_b * M_b, bone end =
// start + W_b * C_b^-1 * direction * length), on real CMU subject 02 data.
#include "analysis/bonemap.h"
#include "analysis/forwardkinematics.h"
#include "io/asfamcconverter.h"
#include "io/takereader.h"

#include <Eigen/Geometry>
#include <QFile>
#include <QHash>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <map>

using namespace mocapcut;

namespace {

const QString kDir = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/asf_amc/");
const QString kBroken = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/");
constexpr double kDeg = M_PI / 180.0;

// ---- A deliberately naive, independent ASF/AMC reader and Acclaim FK -------

struct RefBone {
    QString name;
    QString parent;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    double length = 0;
    Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
    QStringList dofs;
    QStringList children;
};

Eigen::Matrix3d rot(QChar axis, double degrees)
{
    const int a = axis.toLower() == QLatin1Char('x') ? 0 : axis.toLower() == QLatin1Char('y') ? 1 : 2;
    return Eigen::AngleAxisd(degrees * kDeg, Eigen::Vector3d::Unit(a)).toRotationMatrix();
}

struct RefAsf {
    std::map<QString, RefBone> bones;
    QStringList rootOrder;

    explicit RefAsf(const QString &path)
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            qFatal("cannot open %s", qPrintable(path));
        const QStringList lines = QString::fromLatin1(f.readAll()).split(QRegularExpression(QStringLiteral("[\r\n]+")));
        QString section;
        RefBone bone;
        bones[QStringLiteral("root")].name = QStringLiteral("root");
        for (const QString &line : lines) {
            const QStringList w = line.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
            if (w.isEmpty())
                continue;
            if (w[0].startsWith(QLatin1Char(':'))) {
                section = w[0];
                continue;
            }
            if (section == QLatin1String(":root") && w[0] == QLatin1String("order"))
                rootOrder = w.mid(1);
            if (section == QLatin1String(":bonedata")) {
                if (w[0] == QLatin1String("begin"))
                    bone = RefBone();
                else if (w[0] == QLatin1String("end"))
                    bones[bone.name] = bone;
                else if (w[0] == QLatin1String("name"))
                    bone.name = w[1];
                else if (w[0] == QLatin1String("direction"))
                    bone.direction = Eigen::Vector3d(w[1].toDouble(), w[2].toDouble(), w[3].toDouble());
                else if (w[0] == QLatin1String("length"))
                    bone.length = w[1].toDouble();
                else if (w[0] == QLatin1String("dof"))
                    bone.dofs = w.mid(1);
                else if (w[0] == QLatin1String("axis")) {
                    // "axis ax ay az XYZ": rotate about X first, then Y, then Z (C = Rz Ry Rx).
                    const QString order = w[4];
                    Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
                    for (QChar a : order)
                        c = rot(a, w[1 + (a.toLower().unicode() - 'x')].toDouble()) * c;
                    bone.c = c;
                }
            }
            if (section == QLatin1String(":hierarchy") && w[0] != QLatin1String("begin") && w[0] != QLatin1String("end")) {
                for (int i = 1; i < w.size(); ++i) {
                    bones[w[0]].children << w[i];
                    bones[w[i]].parent = w[0];
                }
            }
        }
    }
};

using RefFrame = QHash<QString, QVector<double>>;

QVector<RefFrame> readRefAmc(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    QVector<RefFrame> frames;
    for (const QString &line : QString::fromLatin1(f.readAll()).split(QRegularExpression(QStringLiteral("[\r\n]+")))) {
        const QStringList w = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (w.isEmpty() || w[0].startsWith(QLatin1Char('#')) || w[0].startsWith(QLatin1Char(':')))
            continue;
        bool isNumber = false;
        w[0].toInt(&isNumber);
        if (isNumber && w.size() == 1) {
            frames.append(RefFrame());
            continue;
        }
        QVector<double> v;
        for (int i = 1; i < w.size(); ++i)
            v << w[i].toDouble();
        frames.last()[w[0]] = v;
    }
    return frames;
}

/** Start (joint) and end positions of every bone, Acclaim style. */
struct RefPose {
    std::map<QString, Eigen::Vector3d> start, end;
};

RefPose acclaimFk(const RefAsf &asf, const RefFrame &frame)
{
    RefPose pose;
    std::map<QString, Eigen::Matrix3d> world; // W_b: bone axis frame -> world
    const QVector<double> r = frame.value(QStringLiteral("root"));
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    for (int i = 0; i < asf.rootOrder.size(); ++i) {
        const QString d = asf.rootOrder[i].toLower();
        if (d.startsWith(QLatin1Char('t')))
            t[d[1].unicode() - 'x'] = r[i];
        else
            m = rot(d[1], r[i]) * m;
    }
    world.insert_or_assign(QStringLiteral("root"), m); // CMU root orientation is 0 0 0
    pose.start.insert_or_assign(QStringLiteral("root"), t);
    pose.end.insert_or_assign(QStringLiteral("root"), t);
    QStringList queue = asf.bones.at(QStringLiteral("root")).children;
    while (!queue.isEmpty()) {
        const QString name = queue.takeFirst();
        const RefBone &b = asf.bones.at(name);
        const RefBone &p = asf.bones.at(b.parent);
        Eigen::Matrix3d mb = Eigen::Matrix3d::Identity();
        const QVector<double> v = frame.value(name);
        for (int i = 0; i < b.dofs.size(); ++i)
            mb = rot(b.dofs[i][1], v[i]) * mb;
        const Eigen::Matrix3d w = world.at(b.parent) * p.c.transpose() * b.c * mb;
        world.insert_or_assign(name, w);
        const Eigen::Vector3d start = pose.end.at(b.parent);
        pose.start.insert_or_assign(name, start);
        pose.end.insert_or_assign(name, Eigen::Vector3d(start + w * b.c.transpose() * (b.direction * b.length)));
        queue << b.children;
    }
    return pose;
}

/** A second, tiny BVH FK (R = product of channel rotations in order) for the converted take. */
std::vector<Eigen::Vector3d> bvhFk(const Skeleton &s, const float *row)
{
    std::vector<Eigen::Vector3d> pos(static_cast<size_t>(s.jointCount()));
    std::vector<Eigen::Matrix3d> rotWorld(static_cast<size_t>(s.jointCount()));
    for (int j = 0; j < s.jointCount(); ++j) {
        const Joint &joint = s.joint(j);
        Eigen::Vector3d offset = joint.offset;
        Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
        for (size_t k = 0; k < joint.channels.size(); ++k) {
            const double v = row[joint.firstChannel + static_cast<int>(k)];
            const int axis = channelAxis(joint.channels[k]);
            if (isRotation(joint.channels[k]))
                local = local * Eigen::AngleAxisd(v * kDeg, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
            else
                offset[axis] = v;
        }
        if (joint.parent < 0) {
            pos[size_t(j)] = offset;
            rotWorld[size_t(j)] = local;
        } else {
            pos[size_t(j)] = pos[size_t(joint.parent)] + rotWorld[size_t(joint.parent)] * offset;
            rotWorld[size_t(j)] = rotWorld[size_t(joint.parent)] * local;
        }
    }
    return pos;
}

Take load(const QString &amc, const QString &asf = QString())
{
    Take take;
    LoadError error;
    const bool ok = AsfAmcReader::readFile(amc, asf, take, error);
    if (!ok)
        qWarning("%s", qPrintable(error.toString()));
    return take;
}

} // namespace

class TestAsfAmc : public QObject {
    Q_OBJECT
private slots:
    void loadsCmuFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("frames");
        QTest::newRow("02_01 walk") << QStringLiteral("02_01.amc") << 343;
        QTest::newRow("02_03 run") << QStringLiteral("02_03.amc") << 173;
        QTest::newRow("02_05 punch") << QStringLiteral("02_05.amc") << 1854;
    }
    void loadsCmuFiles()
    {
        QFETCH(QString, file);
        QFETCH(int, frames);
        Take take;
        LoadError error;
        QVERIFY2(AsfAmcReader::readFile(kDir + file, QString(), take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), frames);
        QCOMPARE(take.formatName, QStringLiteral("ASF/AMC"));
        QCOMPARE(take.motion.frameTime(), 1.0 / 120.0);
        QCOMPARE(take.upAxis, UpAxis::Y);
        QVERIFY2(take.warnings.isEmpty(), qPrintable(take.warnings.join(QLatin1Char('\n'))));
        // 31 bones (root + 30) plus an End Site for each of the 7 leaves.
        QCOMPARE(take.skeleton.jointCount(), 38);
        QCOMPARE(take.skeleton.animatedJointCount(), 31);
        // root 6 + 28 bones with dofs x 3 rotation channels; lhipjoint/rhipjoint have none.
        QCOMPARE(take.skeleton.channelCount(), 90);
        QCOMPARE(take.motion.channelCount(), 90);
        const Joint &root = take.skeleton.joint(0);
        QCOMPARE(root.name, QStringLiteral("root"));
        QCOMPARE(root.channels.size(), size_t(6));
        QCOMPARE(root.channels[0], Channel::Xposition);
        QCOMPARE(root.channels[3], Channel::Zrotation);
        QCOMPARE(root.channels[4], Channel::Xrotation);
        QCOMPARE(root.channels[5], Channel::Yrotation);
        QVERIFY(take.skeleton.joint(take.skeleton.indexOf(QStringLiteral("lhipjoint"))).channels.empty());
        QCOMPARE(take.skeleton.joint(take.skeleton.indexOf(QStringLiteral("ltibia"))).channels.size(), size_t(3));
        QVERIFY(take.skeleton.indexOf(QStringLiteral("ltoes_End")) > 0);
        for (int j = 0; j < take.skeleton.jointCount(); ++j)
            QVERIFY(take.skeleton.joint(j).parent < j);
        for (float v : take.motion.data())
            QVERIFY(std::isfinite(v));
        // The CMU names are understood by the bone map.
        const BoneMapResult map = detectBoneMap(take.skeleton);
        QVERIFY2(map.ok(), qPrintable(map.message));
    }

    void offsetsComeFromParentBone()
    {
        const Take take = load(kDir + QStringLiteral("02_01.amc"));
        const Skeleton &s = take.skeleton;
        // ltibia starts where lfemur ends: its offset is lfemur's direction * length.
        const Eigen::Vector3d lfemur = Eigen::Vector3d(0.34202, -0.939693, 0).normalized() * 7.59371;
        QVERIFY((s.joint(s.indexOf(QStringLiteral("ltibia"))).offset - lfemur).norm() < 1e-9);
        // lfemur's offset is lhipjoint's, and root's children start at the root.
        const Eigen::Vector3d lhip = Eigen::Vector3d(0.655637, -0.713449, 0.247245).normalized() * 2.52691;
        QVERIFY((s.joint(s.indexOf(QStringLiteral("lfemur"))).offset - lhip).norm() < 1e-9);
        QVERIFY(s.joint(s.indexOf(QStringLiteral("lhipjoint"))).offset.norm() < 1e-12);
        const Joint &toesEnd = s.joint(s.indexOf(QStringLiteral("ltoes_End")));
        QVERIFY(toesEnd.isEndSite);
        QCOMPARE(s.joint(toesEnd.parent).name, QStringLiteral("ltoes"));
        QVERIFY(std::abs(toesEnd.offset.norm() - 1.11249) < 1e-9);
    }

    void matchesAcclaimForwardKinematics_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("02_01 walk") << QStringLiteral("02_01.amc");
        QTest::newRow("02_05 punch") << QStringLiteral("02_05.amc");
    }
    void matchesAcclaimForwardKinematics()
    {
        QFETCH(QString, file);
        const Take take = load(kDir + file);
        QVERIFY(take.motion.frameCount() > 0);
        const RefAsf asf(kDir + QStringLiteral("02.asf"));
        const QVector<RefFrame> frames = readRefAmc(kDir + file);
        QCOMPARE(frames.size(), take.motion.frameCount());
        const Skeleton &s = take.skeleton;
        const ForwardKinematics fk(s);
        std::vector<Eigen::Vector3d> pos(static_cast<size_t>(s.jointCount()));
        double worst = 0;
        int checked = 0;
        for (int f = 0; f < take.motion.frameCount(); f += 7) {
            const RefPose ref = acclaimFk(asf, frames[f]);
            fk.pose(take.motion.row(f), pos.data());
            const std::vector<Eigen::Vector3d> mine = bvhFk(s, take.motion.row(f));
            for (int j = 0; j < s.jointCount(); ++j) {
                const Joint &joint = s.joint(j);
                const Eigen::Vector3d expected = joint.isEndSite ? ref.end.at(s.joint(joint.parent).name)
                                                                 : ref.start.at(joint.name);
                worst = std::max({worst, (pos[size_t(j)] - expected).norm(), (mine[size_t(j)] - expected).norm()});
                ++checked;
            }
        }
        QVERIFY(checked > 1000);
        QVERIFY2(worst < 1e-4, qPrintable(QStringLiteral("worst joint distance %1").arg(worst)));
    }

    void boneLengthsAreConstant()
    {
        const Take take = load(kDir + QStringLiteral("02_03.amc"));
        const Skeleton &s = take.skeleton;
        const std::vector<float> all = ForwardKinematics(s).allPositions(take.motion);
        const int n = s.jointCount();
        QCOMPARE(all.size(), size_t(take.motion.frameCount()) * size_t(n) * 3);
        double worst = 0;
        for (int f = 0; f < take.motion.frameCount(); ++f) {
            const float *p = all.data() + size_t(f) * size_t(n) * 3;
            for (int j = 1; j < n; ++j) {
                const int q = s.joint(j).parent;
                const Eigen::Vector3d d(p[3 * j] - p[3 * q], p[3 * j + 1] - p[3 * q + 1], p[3 * j + 2] - p[3 * q + 2]);
                worst = std::max(worst, std::abs(d.norm() - s.joint(j).offset.norm()));
            }
        }
        QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));
    }

    void walkMovesForwardWithAlternatingFootContact()
    {
        const Take take = load(kDir + QStringLiteral("02_01.amc"));
        const Skeleton &s = take.skeleton;
        const ForwardKinematics fk(s);
        const int frames = take.motion.frameCount();
        // Ankles: the lfoot/rfoot joints sit at the start of the foot bones.
        const int lankle = s.indexOf(QStringLiteral("lfoot")), rankle = s.indexOf(QStringLiteral("rfoot"));
        QVERIFY(lankle > 0 && rankle > 0);
        std::vector<Eigen::Vector3d> pos(size_t(s.jointCount()));
        Eigen::Vector3d first = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
        double minRootY = 1e9, maxRootY = -1e9, minStance = 1e9, maxStance = -1e9, highestSwing = 0;
        QString swings; // which foot is in the air, collapsed: "RLRLR"
        for (int f = 0; f < frames; ++f) {
            fk.pose(take.motion.row(f), pos.data());
            const Eigen::Vector3d root = pos[0];
            if (f == 0)
                first = root;
            last = root;
            minRootY = std::min(minRootY, root.y());
            maxRootY = std::max(maxRootY, root.y());
            const double l = pos[size_t(lankle)].y(), r = pos[size_t(rankle)].y();
            minStance = std::min(minStance, std::min(l, r));
            maxStance = std::max(maxStance, std::min(l, r));
            highestSwing = std::max(highestSwing, std::abs(l - r));
            const QChar swing = l - r > 1.5 ? QLatin1Char('L') : r - l > 1.5 ? QLatin1Char('R') : QChar();
            if (!swing.isNull() && (swings.isEmpty() || swings.back() != swing))
                swings += swing;
        }
        // Forward: the root travels horizontally far more than it bobs up and down.
        const double travel = std::hypot(last.x() - first.x(), last.z() - first.z());
        QVERIFY2(travel > 40.0, qPrintable(QString::number(travel)));
        QVERIFY(maxRootY - minRootY < 0.05 * travel);
        // Y is up: the pelvis is far above the ankles.
        QVERIFY(minRootY - maxStance > 12.0);
        // Walking never leaves the ground: the lower ankle always stays near the floor
        // (the capture floor rises ~1 unit over the walk), while the other one swings
        // well above it, left and right in turn, step after step.
        QVERIFY2(maxStance - minStance < 1.5, qPrintable(QString::number(maxStance - minStance)));
        QVERIFY2(highestSwing > 2.5, qPrintable(QString::number(highestSwing)));
        QVERIFY2(swings.size() >= 5, qPrintable(swings));
    }

    void eulerBakingRoundTrips()
    {
        // Random rotations -> Z X Y angles -> Rz Rx Ry gives the rotation back,
        // including at gimbal lock (X = +-90 degrees).
        std::srand(7);
        for (int i = 0; i < 2000; ++i) {
            Eigen::Matrix3d r;
            if (i < 20) {
                const double sign = i % 2 ? 1.0 : -1.0;
                r = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(sign * M_PI / 2, Eigen::Vector3d::UnitX())
                    * Eigen::AngleAxisd(-0.3 * i, Eigen::Vector3d::UnitY());
            } else {
                r = Eigen::Quaterniond(Eigen::Vector4d::Random()).normalized().toRotationMatrix();
            }
            const Eigen::Vector3d e = asfEulerZxy(r);
            QVERIFY(std::abs(e[1]) <= M_PI / 2 + 1e-12);
            const Eigen::Matrix3d back = (Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitX())
                                          * Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitY())).toRotationMatrix();
            QVERIFY2((back - r).cwiseAbs().maxCoeff() < 1e-9, qPrintable(QString::number(i)));
        }
    }

    void anglesAreContinuous()
    {
        // Baked Euler angles are unwrapped: no channel jumps by more than 30 degrees
        // between frames of the real takes (the motion itself is smooth at 120 fps).
        for (const char *file : {"02_01.amc", "02_03.amc", "02_05.amc"}) {
            const Take take = load(kDir + QLatin1String(file));
            const Motion &m = take.motion;
            float worst = 0;
            for (int f = 1; f < m.frameCount(); ++f)
                for (int c = 3; c < m.channelCount(); ++c)
                    worst = std::max(worst, std::abs(m.value(f, c) - m.value(f - 1, c)));
            QVERIFY2(worst < 30.0f, qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(file)).arg(worst)));
        }
    }

    void brokenFilesGiveLocatedErrors_data()
    {
        QTest::addColumn<QString>("asf");
        QTest::addColumn<QString>("amc");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("message");
        const QString goodAsf = kDir + QStringLiteral("02.asf");
        const QString goodAmc = kDir + QStringLiteral("02_01.amc");
        QTest::newRow("asf hierarchy names an undefined bone") << kBroken + "asf_hierarchy_unknown_bone.asf" << goodAmc << 316 << 12
                                                                << "the hierarchy refers to bone 'ltibai', which :bonedata does not define";
        QTest::newRow("asf unknown dof") << kBroken + "asf_unknown_dof.asf" << goodAmc << 31 << 15
                                         << "unknown degree of freedom 'rw'; expected rx, ry, rz, tx, ty or tz";
        QTest::newRow("asf letters in a number") << kBroken + "asf_letters_in_number.asf" << goodAmc << 40 << 13
                                                 << "expected a number, found '7.28x17'";
        QTest::newRow("asf truncated") << kBroken + "asf_truncated.asf" << goodAmc << 85 << 39
                                       << "unexpected end of file: the bone that starts on line 82 has no 'end'";
        QTest::newRow("asf without hierarchy") << kBroken + "asf_missing_hierarchy.asf" << goodAmc << 311 << 0
                                               << "the file has no :hierarchy section";
        QTest::newRow("amc wrong value count") << goodAsf << kBroken + "amc_wrong_value_count.amc" << 30 << 25
                                               << "bone 'lfemur' has 3 degree(s) of freedom but the line has 2 value(s)";
        QTest::newRow("amc letters in a number") << goodAsf << kBroken + "amc_letters_in_number.amc" << 57 << 8
                                                 << "expected a number, found '11.5x302'";
        QTest::newRow("amc truncated") << goodAsf << kBroken + "amc_truncated.amc" << 80 << 34
                                       << "unexpected end of file: frame 3 (line 64) has no values for bone 'lfemur'";
        QTest::newRow("amc unknown bone") << goodAsf << kBroken + "amc_unknown_bone.amc" << 15 << 1
                                          << "unknown bone 'rwirst'; the skeleton does not define it";
        QTest::newRow("amc NaN") << goodAsf << kBroken + "amc_nan.amc" << 11 << 14 << "expected a number, found 'nan'";
        QTest::newRow("amc missing frame number") << goodAsf << kBroken + "amc_missing_frame_line.amc" << 34 << 1
                                                  << "bone 'root' appears twice in frame 1";
    }
    void brokenFilesGiveLocatedErrors()
    {
        QFETCH(QString, asf);
        QFETCH(QString, amc);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, message);
        Take take;
        take.formatName = QStringLiteral("untouched");
        LoadError error;
        QVERIFY(!AsfAmcReader::readFile(amc, asf, take, error));
        QVERIFY(error.isError());
        QVERIFY(!error.cancelled);
        QCOMPARE(error.message, message);
        QCOMPARE(error.line, line);
        if (column > 0)
            QCOMPARE(error.column, column);
        const QString broken = asf.contains(QLatin1String("/broken/")) ? asf : amc;
        QCOMPARE(error.file, broken);
        QVERIFY(error.toString().startsWith(QStringLiteral("%1:%2:").arg(broken).arg(line)));
        QCOMPARE(take.formatName, QStringLiteral("untouched")); // out is left alone on failure
    }

    void everyBrokenAsfAmcFileIsTested()
    {
        // Each asf_/amc_ file of the corpus must appear in the table above.
        const QStringList files = QDir(kBroken).entryList({QStringLiteral("asf_*"), QStringLiteral("amc_*")}, QDir::Files);
        QCOMPARE(files.size(), 11);
    }

    void progressAndCancel()
    {
        Take take;
        LoadError error;
        qint64 lastDone = -1, total = 0;
        int calls = 0;
        QVERIFY(AsfAmcReader::readFile(kDir + QStringLiteral("02_05.amc"), QString(), take, error,
                                       [&](qint64 done, qint64 all) {
                                           [&] { QVERIFY(done >= lastDone); }();
                                           lastDone = done;
                                           total = all;
                                           ++calls;
                                           return true;
                                       }));
        QVERIFY(calls >= 10);
        QCOMPARE(lastDone, total);
        QCOMPARE(total, QFileInfo(kDir + QStringLiteral("02_05.amc")).size());

        int cancelCalls = 0;
        Take untouched;
        QVERIFY(!AsfAmcReader::readFile(kDir + QStringLiteral("02_05.amc"), QString(), untouched, error,
                                        [&](qint64, qint64) { return ++cancelCalls < 3; }));
        QVERIFY(error.cancelled);
        QVERIFY(error.isError());
        QCOMPARE(cancelCalls, 3);
        QCOMPARE(untouched.motion.frameCount(), 0);
    }

    void readTakeDispatchesByExtension()
    {
        Take take;
        LoadError error;
        QVERIFY2(readTake(kDir + QStringLiteral("02_03.amc"), take, error), qPrintable(error.toString()));
        QCOMPARE(take.formatName, QStringLiteral("ASF/AMC"));
        QCOMPARE(take.motion.frameCount(), 173);
        QCOMPARE(take.sourcePath, QFileInfo(kDir + QStringLiteral("02_03.amc")).absoluteFilePath());

        QVERIFY(readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), take, error));
        QCOMPARE(take.formatName, QStringLiteral("BVH"));

        QVERIFY(!readTake(kDir + QStringLiteral("02.asf"), take, error));
        QVERIFY(error.message.contains(QLatin1String(".amc")));
        QVERIFY(!readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/PROVENANCE.md"), take, error));
        QVERIFY(error.message.contains(QLatin1String("'.md'")));
        QCOMPARE(error.file, QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/PROVENANCE.md"));
    }

    void findsSkeletonBesideMotion()
    {
        // <subject>_<trial>.amc -> <subject>.asf; otherwise the only .asf in the folder.
        QTemporaryDir dir;
        QVERIFY(QFile::copy(kDir + QStringLiteral("02.asf"), dir.filePath(QStringLiteral("walker.asf"))));
        QVERIFY(QFile::copy(kBroken + QStringLiteral("amc_nan.amc"), dir.filePath(QStringLiteral("take.amc"))));
        QFile amc(dir.filePath(QStringLiteral("take.amc")));
        QVERIFY(amc.open(QIODevice::ReadWrite));
        QByteArray text = amc.readAll().replace("head 2.97226 nan -1.92752", "head 2.97226 2.54741 -1.92752");
        amc.resize(0);
        amc.write(text);
        amc.close();
        Take take;
        LoadError error;
        QVERIFY2(readTake(dir.filePath(QStringLiteral("take.amc")), take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 3);
        QVERIFY(QFile::copy(kDir + QStringLiteral("02.asf"), dir.filePath(QStringLiteral("other.asf"))));
        QVERIFY(!readTake(dir.filePath(QStringLiteral("take.amc")), take, error));
        QVERIFY(error.message.contains(QLatin1String(".asf")));
        QCOMPARE(error.line, 0);
    }

    void translationDofsAndAxisFrame()
    {
        // A hand-made skeleton: bone "b" points up (length 2), its axis frame is turned
        // 90 degrees about Z and it has translation dofs. With tx = 1 and rz = 90 the bone
        // starts at C*(1,0,0) = (0,1,0) and, rotated by C*Rz(90)*C^-1 = Rz(90), points along -X.
        QTemporaryDir dir;
        auto write = [&](const QString &name, const QByteArray &text) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        };
        write(QStringLiteral("t.asf"),
              ":version 1.10\r:units\r  angle deg\r:root\r  order TX TY TZ RX RY RZ\r  axis XYZ\r"
              "  position 0 0 0\r  orientation 0 0 0\r:bonedata\r  begin\r    name b\r    direction 0 3 0\r"
              "    length 2\r    axis 0 0 90 XYZ\r    dof tx ty tz rz\r    limits (-inf inf)\r  (-inf inf)\r"
              "  (-inf inf) (-180 180)\r  end\r:hierarchy\r  begin\r    root b\r  end\r");
        write(QStringLiteral("t_1.amc"), ":FULLY-SPECIFIED\n:DEGREES\n:SAMPLES-PER-SECOND 30\n1\nroot 0 0 0 0 0 0\nb 1 0 0 90\n"
                                         "2\nroot 5 0 0 0 0 0\nb 0 0 0 0\n");
        Take take;
        LoadError error;
        QVERIFY2(readTake(dir.filePath(QStringLiteral("t_1.amc")), take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 2);
        QCOMPARE(take.motion.frameTime(), 1.0 / 30);
        const Skeleton &s = take.skeleton;
        QCOMPARE(s.jointCount(), 3);
        QCOMPARE(s.joint(1).channels.size(), size_t(6)); // X/Y/Z position + Z/X/Y rotation
        QCOMPARE(s.joint(1).channels[0], Channel::Xposition);
        QCOMPARE(s.joint(1).channels[3], Channel::Zrotation);
        const ForwardKinematics fk(s);
        std::vector<Eigen::Vector3d> pos(3);
        fk.pose(take.motion.row(0), pos.data());
        QVERIFY((pos[1] - Eigen::Vector3d(0, 1, 0)).norm() < 1e-5);
        QVERIFY((pos[2] - Eigen::Vector3d(-2, 1, 0)).norm() < 1e-5);
        fk.pose(take.motion.row(1), pos.data());
        QVERIFY((pos[0] - Eigen::Vector3d(5, 0, 0)).norm() < 1e-5);
        QVERIFY((pos[2] - Eigen::Vector3d(5, 2, 0)).norm() < 1e-5);
    }

    void truncationsNeverCrash()
    {
        // Every prefix (in steps) of the skeleton and of the motion either loads or fails
        // with a located message; none crashes or hangs.
        QTemporaryDir dir;
        QFile asfIn(kDir + QStringLiteral("02.asf")), amcIn(kDir + QStringLiteral("02_01.amc"));
        QVERIFY(asfIn.open(QIODevice::ReadOnly) && amcIn.open(QIODevice::ReadOnly));
        const QByteArray asf = asfIn.readAll(), amc = amcIn.read(6000);
        const QString asfPath = dir.filePath(QStringLiteral("p.asf")), amcPath = dir.filePath(QStringLiteral("p_01.amc"));
        auto write = [](const QString &path, const QByteArray &data) {
            QFile f(path);
            f.open(QIODevice::WriteOnly);
            f.write(data);
        };
        int failures = 0, loads = 0;
        write(amcPath, amc);
        for (qsizetype n = 0; n < asf.size(); n += 37) {
            write(asfPath, asf.left(n));
            Take take;
            LoadError error;
            if (AsfAmcReader::readFile(amcPath, asfPath, take, error))
                ++loads;
            else {
                ++failures;
                QVERIFY(!error.message.isEmpty());
                QCOMPARE(error.file, asfPath);
            }
        }
        write(asfPath, asf);
        for (qsizetype n = 0; n < amc.size(); n += 13) {
            write(amcPath, amc.left(n));
            Take take;
            LoadError error;
            if (AsfAmcReader::readFile(amcPath, asfPath, take, error)) {
                ++loads;
                QVERIFY(take.motion.frameCount() >= 1);
            } else {
                ++failures;
                QVERIFY(!error.message.isEmpty());
                QCOMPARE(error.file, amcPath);
                QVERIFY(error.line >= 1);
            }
        }
        QVERIFY(failures > 300);
        QVERIFY(loads > 0);
    }

    void radiansAndDegreesAgree()
    {
        // The same skeleton and motion written in radians load to the same rows.
        QTemporaryDir dir;
        QFile asfIn(kDir + QStringLiteral("02.asf"));
        QVERIFY(asfIn.open(QIODevice::ReadOnly));
        QString asf = QString::fromLatin1(asfIn.readAll());
        asf.replace(QLatin1String("angle deg"), QLatin1String("angle rad"));
        const QRegularExpression axisRe(QStringLiteral("axis (\\S+) (\\S+) (\\S+)\\s+XYZ"));
        QString converted;
        qsizetype at = 0;
        for (auto it = axisRe.globalMatch(asf); it.hasNext();) {
            const auto m = it.next();
            converted += asf.mid(at, m.capturedStart() - at);
            converted += QStringLiteral("axis %1 %2 %3 XYZ").arg(m.captured(1).toDouble() * kDeg, 0, 'g', 17)
                             .arg(m.captured(2).toDouble() * kDeg, 0, 'g', 17).arg(m.captured(3).toDouble() * kDeg, 0, 'g', 17);
            at = m.capturedEnd();
        }
        converted += asf.mid(at);
        QFile asfOut(dir.filePath(QStringLiteral("r.asf")));
        QVERIFY(asfOut.open(QIODevice::WriteOnly));
        asfOut.write(converted.toLatin1());
        asfOut.close();

        const QVector<RefFrame> frames = readRefAmc(kDir + QStringLiteral("02_01.amc"));
        QString amc = QStringLiteral(":FULLY-SPECIFIED\n:RADIANS\n");
        for (int f = 0; f < 5; ++f) {
            amc += QString::number(f + 1) + QLatin1Char('\n');
            for (auto it = frames[f].begin(); it != frames[f].end(); ++it) {
                amc += it.key();
                for (int i = 0; i < it.value().size(); ++i) {
                    const bool translation = it.key() == QLatin1String("root") && i < 3;
                    amc += QLatin1Char(' ') + QString::number(translation ? it.value()[i] : it.value()[i] * kDeg, 'g', 17);
                }
                amc += QLatin1Char('\n');
            }
        }
        QFile amcOut(dir.filePath(QStringLiteral("r_01.amc")));
        QVERIFY(amcOut.open(QIODevice::WriteOnly));
        amcOut.write(amc.toLatin1());
        amcOut.close();

        const Take rad = load(dir.filePath(QStringLiteral("r_01.amc")));
        const Take deg = load(kDir + QStringLiteral("02_01.amc"));
        QCOMPARE(rad.motion.frameCount(), 5);
        QCOMPARE(rad.skeleton, deg.skeleton);
        for (int f = 0; f < 5; ++f)
            for (int c = 0; c < deg.motion.channelCount(); ++c)
                QVERIFY(std::abs(rad.motion.value(f, c) - deg.motion.value(f, c)) < 1e-3f);
    }
};

QTEST_GUILESS_MAIN(TestAsfAmc)
#include "tst_asfamc.moc"
