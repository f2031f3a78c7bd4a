// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's bone-angle features: known poses, invariants on real takes, the
// two-thread path, progress and cancellation, the leading T-pose frame.
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "io/takereader.h"

#include "analysistesthelpers.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

Take load(const QString &relative)
{
    Take take;
    LoadError error;
    if (!readTake(kData + QLatin1Char('/') + relative, take, error))
        qFatal("%s", qPrintable(error.toString()));
    return take;
}

FeatureSignal features(const Take &take)
{
    const BoneMapResult map = detectBoneMap(take.skeleton);
    FeatureSignal s;
    QString error;
    if (!map.ok() || !computeFeatures(take, map.map, s, &error))
        qFatal("features failed: %s %s", qPrintable(map.message), qPrintable(error));
    return s;
}

/** Independent per-frame computation: full FK in double, angles with Eigen. */
std::array<double, kLimbBoneCount> referenceAngles(const Take &take, const BoneMap &map, int frame)
{
    ForwardKinematics fk(take.skeleton);
    std::vector<Eigen::Vector3d> p(size_t(take.skeleton.jointCount()));
    fk.pose(take.motion.row(frame), p.data());
    auto vec = [&](const BoneRef &b) { return Eigen::Vector3d(p[size_t(b.to)] - p[size_t(b.from)]); };
    const Eigen::Vector3d c = vec(map.bone(FeatureBone::Central));
    std::array<double, kLimbBoneCount> a{};
    for (int k = 0; k < kLimbBoneCount; ++k) {
        const Eigen::Vector3d v = vec(map.bones[size_t(k)]);
        a[size_t(k)] = std::atan2(v.cross(c).norm(), v.dot(c)); // another formula for the same angle
    }
    return a;
}

/** A take of `frames` rows made by repeating the rows of `base`. */
Take repeated(const Take &base, int frames)
{
    Take t = base;
    const int ch = base.motion.channelCount();
    std::vector<float> data(size_t(frames) * size_t(ch));
    for (int f = 0; f < frames; ++f) {
        const float *src = base.motion.row(f % base.motion.frameCount());
        std::copy(src, src + ch, data.begin() + std::ptrdiff_t(f) * ch);
    }
    t.motion.assign(std::move(data), frames, ch, base.motion.frameTime());
    return t;
}

} // namespace

class TestFeatures : public QObject {
    Q_OBJECT
private slots:
    void syntheticTPose()
    {
        Take take;
        take.skeleton = testing::makeTPoseHumanoid();
        take.motion = Motion(3, take.skeleton.channelCount(), 1 / 120.0);
        // Frame 1: whole body turned and leaning (root rotation only): same angles.
        take.motion.row(1)[3] = 30;
        take.motion.row(1)[4] = -40;
        take.motion.row(1)[5] = 75;
        // Frame 2: left elbow (LeftForeArm Z rotation) bent 90 degrees up: forearm along +Y.
        const int elbow = take.skeleton.indexOf(QStringLiteral("LeftForeArm"));
        take.motion.row(2)[take.skeleton.joint(elbow).firstChannel] = 90;
        const FeatureSignal s = features(take);
        QCOMPARE(s.frameCount, 3);
        for (int f = 0; f < 2; ++f) {
            for (int k = 0; k < 4; ++k) // arms perpendicular to the spine
                QVERIFY2(std::abs(s.angle(f, k) - M_PI / 2) < 1e-5, qPrintable(QString::number(s.angle(f, k))));
            for (int k = 4; k < 8; ++k) // legs straight down: opposite to the spine
                QVERIFY2(std::abs(s.angle(f, k) - M_PI) < 1e-3, qPrintable(QString::number(s.angle(f, k))));
            QVERIFY(std::abs(s.q[size_t(f)] - M_PI * std::sqrt(5.0)) < 1e-3);
        }
        QVERIFY(std::abs(s.angle(2, int(FeatureBone::LeftForearm))) < 1e-5); // parallel to the spine
        QVERIFY(std::abs(s.angle(2, int(FeatureBone::LeftUpperArm)) - M_PI / 2) < 1e-5);
    }

    void realTPoseFrame()
    {
        // cgspeed frame 0 is a T-pose: arms about 90 degrees from the spine, legs about 180.
        const FeatureSignal s = features(load(QStringLiteral("cmu/bvh/13_29.bvh")));
        for (int k = 0; k < 4; ++k)
            QVERIFY2(std::abs(s.angle(0, k) * 180 / M_PI - 90) < 15, qPrintable(QString::number(s.angle(0, k) * 180 / M_PI)));
        for (int k = 4; k < 8; ++k)
            QVERIFY2(s.angle(0, k) * 180 / M_PI > 165, qPrintable(QString::number(s.angle(0, k) * 180 / M_PI)));
    }

    void invariantsOnRealTakes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("13_29") << QStringLiteral("cmu/bvh/13_29.bvh");
        QTest::newRow("mixamo") << QStringLiteral("bvh/mixamo_style__bvh-python_test_freebvh.bvh");
        QTest::newRow("sfu") << QStringLiteral("bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh");
        QTest::newRow("poser") << QStringLiteral("bvh/threejs_pirouette_first3frames.bvh");
        QTest::newRow("asf/amc 02_05") << QStringLiteral("cmu/asf_amc/02_05.amc");
    }
    void invariantsOnRealTakes()
    {
        QFETCH(QString, file);
        const Take take = load(file);
        const FeatureSignal s = features(take);
        QCOMPARE(s.frameCount, take.motion.frameCount());
        QCOMPARE(s.frameTime, take.motion.frameTime());
        QCOMPARE(s.q.size(), size_t(s.frameCount));
        QCOMPARE(s.angles.size(), size_t(s.frameCount) * kLimbBoneCount);
        double spread = 0;
        for (int f = 0; f < s.frameCount; ++f) {
            double sum = 0;
            for (int k = 0; k < kLimbBoneCount; ++k) {
                const float a = s.angle(f, k);
                QVERIFY(a >= 0.0f && a <= float(M_PI));
                sum += double(a) * a;
            }
            QVERIFY(s.q[size_t(f)] >= 0.0f);
            QVERIFY(std::abs(s.q[size_t(f)] - std::sqrt(sum)) < 1e-4);
            spread = std::max(spread, double(std::abs(s.q[size_t(f)] - s.q[0])));
        }
        if (s.frameCount > 10)
            QVERIFY(spread > 0.05); // the signal moves with the motion
        // Against an independent computation on a few frames.
        for (int f : {0, s.frameCount / 2, s.frameCount - 1}) {
            const auto ref = referenceAngles(take, s.boneMap, f);
            for (int k = 0; k < kLimbBoneCount; ++k)
                QVERIFY2(std::abs(ref[size_t(k)] - s.angle(f, k)) < 1e-4,
                         qPrintable(QStringLiteral("frame %1 bone %2: %3 vs %4").arg(f).arg(k).arg(ref[size_t(k)]).arg(s.angle(f, k))));
        }
    }

    void rootRotationDoesNotChangeAngles()
    {
        // The angles are between bones of one body: turning the whole body changes nothing.
        Take take = load(QStringLiteral("cmu/bvh/13_29.bvh"));
        const FeatureSignal before = features(take);
        const Joint &root = take.skeleton.joint(0);
        for (int f = 0; f < take.motion.frameCount(); ++f)
            for (size_t c = 0; c < root.channels.size(); ++c)
                take.motion.row(f)[root.firstChannel + int(c)] += isRotation(root.channels[c]) ? float(17 + 3 * c) : 100.0f;
        const FeatureSignal after = features(take);
        double worst = 0;
        for (size_t i = 0; i < before.angles.size(); ++i)
            worst = std::max(worst, double(std::abs(before.angles[i] - after.angles[i])));
        QVERIFY2(worst < 2e-3, qPrintable(QString::number(worst)));
    }

    void longTakeUsesTwoThreadsWithSameResult()
    {
        const Take base = load(QStringLiteral("cmu/bvh/14_20.bvh"));
        const Take longTake = repeated(base, 25000);
        const FeatureSignal a = features(base);
        const FeatureSignal b = features(longTake);
        QCOMPARE(b.frameCount, 25000);
        for (int f : {0, 1, 12499, 12500, 12501, 24999}) {
            const int g = f % base.motion.frameCount();
            for (int k = 0; k < kLimbBoneCount; ++k)
                QCOMPARE(b.angle(f, k), a.angle(g, k));
            QCOMPARE(b.q[size_t(f)], a.q[size_t(g)]);
        }
    }

    void progressAndCancel()
    {
        const Take take = repeated(load(QStringLiteral("cmu/bvh/14_20.bvh")), 30000);
        const BoneMap map = detectBoneMap(take.skeleton).map;
        FeatureSignal s;
        QString error = QStringLiteral("unchanged");
        int calls = 0;
        qint64 lastDone = -1;
        QVERIFY(computeFeatures(take, map, s, &error, [&](qint64 done, qint64 total) {
            ++calls;
            lastDone = done;
            return done <= total;
        }));
        QVERIFY(calls > 2);
        QCOMPARE(lastDone, qint64(30000));
        QVERIFY(!computeFeatures(take, map, s, &error, [&](qint64 done, qint64) { return done < 5000; }));
        QVERIFY(error.isEmpty()); // cancelled is not an error
    }

    void incompleteMapIsRefused()
    {
        const Take take = load(QStringLiteral("cmu/bvh/13_29.bvh"));
        BoneMap map = detectBoneMap(take.skeleton).map;
        map.bone(FeatureBone::RightShin) = BoneRef();
        FeatureSignal s;
        QString error;
        QVERIFY(!computeFeatures(take, map, s, &error));
        QVERIFY(!error.isEmpty());
    }

    void leadingReferenceFrame_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("expected");
        QTest::newRow("13_29 (cgspeed T-pose)") << QStringLiteral("cmu/bvh/13_29.bvh") << 1;
        QTest::newRow("14_14") << QStringLiteral("cmu/bvh/14_14.bvh") << 1;
        QTest::newRow("genuine cgspeed 01_01") << QStringLiteral("bvh/cgspeed_cmu_01_01__assimp.bvh") << 1;
        QTest::newRow("genuine cgspeed 12_01") << QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh") << 1;
        QTest::newRow("xia (no T-pose)") << QStringLiteral("bvh/xia_style_neutral_01_000__deep-motion-editing.bvh") << 0;
        QTest::newRow("sfu") << QStringLiteral("bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh") << 0;
        QTest::newRow("mixamo 30 fps") << QStringLiteral("bvh/mixamo_style__bvh-python_test_freebvh.bvh") << 0;
        QTest::newRow("asf/amc 02_01") << QStringLiteral("cmu/asf_amc/02_01.amc") << 0;
        QTest::newRow("asf/amc 02_05") << QStringLiteral("cmu/asf_amc/02_05.amc") << 0;
    }
    void leadingReferenceFrame()
    {
        QFETCH(QString, file);
        QFETCH(int, expected);
        QCOMPARE(leadingReferenceFrames(features(load(file))), expected);
    }
};

QTEST_GUILESS_MAIN(TestFeatures)
#include "tst_features.moc"
