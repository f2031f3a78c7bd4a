// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the key reduction of the FBX export: each curve's keys span the clip, every frame
// is rebuilt within the tolerance as importers rebuild it from the curves (each angle
// interpolated linearly, the rotation of the three at the union of their key times, slerped
// and linearly interpolated quaternions between those times), and on a real take curves
// keep keys of their own, fewer than the frames.
#include "io/channelpose.h"
#include "io/curvekeyreduction.h"
#include "io/eulerxyz.h"
#include "io/takereader.h"

#include <Eigen/Geometry>
#include <QTest>
#include <algorithm>
#include <cmath>

using namespace mocapcut;

namespace {

constexpr double kTolerance = 0.002; // degrees, as the FBX export
constexpr double kStep = 1.0 / 512.0; // the FBX export's rounding of key values

std::vector<Eigen::Vector3f> ramp(int frames, const Eigen::Vector3f &from, const Eigen::Vector3f &to)
{
    std::vector<Eigen::Vector3f> out;
    for (int f = 0; f < frames; ++f)
        out.push_back(from + (to - from) * (float(f) / float(frames - 1)));
    return out;
}

Eigen::Quaterniond quaternionOf(const Eigen::Vector3d &degrees) { return Eigen::Quaterniond(rotationOfEulerXyzDegrees(degrees)); }

/** Every curve's keys sorted, distinct, from the first frame to the last. */
bool spansTheClip(const CurveKeyFrames &keys, int frames)
{
    for (const std::vector<int> &k : keys)
        if (k.empty() || k.front() != 0 || k.back() != frames - 1 || !std::is_sorted(k.begin(), k.end())
            || std::adjacent_find(k.begin(), k.end()) != k.end())
            return false;
    return true;
}

/**
 * The largest error, in degrees, of what an importer rebuilds from the curves' keys at every
 * frame, against the frames' exact values (written the same when not given): each curve
 * interpolated linearly between its own keys (per angle, and the rotation of the three), and
 * between two consecutive times of the union of the keys the rotations there slerped and
 * interpolated linearly as quaternions.
 */
double worstError(const std::vector<Eigen::Vector3f> &exact, const CurveKeyFrames &keys,
                  const std::vector<Eigen::Vector3f> *writtenValues = nullptr)
{
    const std::vector<Eigen::Vector3f> &written = writtenValues ? *writtenValues : exact;
    const int n = int(exact.size());
    std::vector<Eigen::Vector3d> curves(size_t(n), Eigen::Vector3d::Zero());
    std::vector<int> unionTimes;
    for (int c = 0; c < 3; ++c) {
        const std::vector<int> &k = keys[size_t(c)];
        unionTimes.insert(unionTimes.end(), k.begin(), k.end());
        for (size_t i = 0; i + 1 < k.size(); ++i)
            for (int f = k[i]; f <= k[i + 1]; ++f) {
                const double t = double(f - k[i]) / double(k[i + 1] - k[i]);
                curves[size_t(f)][c] = written[size_t(k[i])][c] + t * (written[size_t(k[i + 1])][c] - written[size_t(k[i])][c]);
            }
    }
    std::sort(unionTimes.begin(), unionTimes.end());
    unionTimes.erase(std::unique(unionTimes.begin(), unionTimes.end()), unionTimes.end());
    double worst = 0;
    auto check = [&](int f, const Eigen::Quaterniond &got) {
        worst = std::max(worst, got.angularDistance(quaternionOf(exact[size_t(f)].cast<double>())) * 180.0 / M_PI);
    };
    for (int f = 0; f < n; ++f) {
        const bool everyCurve = std::all_of(keys.begin(), keys.end(), [f](const std::vector<int> &k) { return std::binary_search(k.begin(), k.end(), f); });
        if (everyCurve)
            continue; // a key of all three: the written values, the rounding's business
        worst = std::max(worst, (curves[size_t(f)] - exact[size_t(f)].cast<double>()).cwiseAbs().maxCoeff());
        check(f, quaternionOf(curves[size_t(f)]));
    }
    for (size_t u = 0; u + 1 < unionTimes.size(); ++u) {
        const int a = unionTimes[u], b = unionTimes[u + 1];
        const Eigen::Quaterniond qa = quaternionOf(curves[size_t(a)]);
        Eigen::Quaterniond qb = quaternionOf(curves[size_t(b)]);
        if (qa.dot(qb) < 0)
            qb.coeffs() = -qb.coeffs();
        for (int f = a + 1; f < b; ++f) {
            const double t = double(f - a) / double(b - a);
            check(f, qa.slerp(t, qb));
            Eigen::Quaterniond linear;
            linear.coeffs() = (1 - t) * qa.coeffs() + t * qb.coeffs();
            check(f, linear.normalized());
        }
    }
    return worst;
}

size_t keyCount(const CurveKeyFrames &keys) { return keys[0].size() + keys[1].size() + keys[2].size(); }

} // namespace

class TestCurveKeyReduction : public QObject {
    Q_OBJECT

private slots:
    void shortCurvesKeepEveryFrame()
    {
        QCOMPARE(rotationKeyFramesPerCurve({}, kTolerance), CurveKeyFrames{});
        const CurveKeyFrames one{std::vector<int>{0}, std::vector<int>{0}, std::vector<int>{0}};
        QCOMPARE(rotationKeyFramesPerCurve({Eigen::Vector3f(1, 2, 3)}, kTolerance), one);
        QCOMPARE(translationKeyFramesPerCurve({Eigen::Vector3f(1, 2, 3)}, 1e-5), one);
        const CurveKeyFrames two{std::vector<int>{0, 1}, std::vector<int>{0, 1}, std::vector<int>{0, 1}};
        QCOMPARE(rotationKeyFramesPerCurve({Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(1, 2, 4)}, kTolerance), two);
    }

    void stillAndLinearCurvesKeepTheirEnds()
    {
        const CurveKeyFrames ends{std::vector<int>{0, 59}, std::vector<int>{0, 59}, std::vector<int>{0, 59}};
        // Still: only the first and last frame, so every curve still spans the clip (no cap on the gap).
        QCOMPARE(rotationKeyFramesPerCurve(std::vector<Eigen::Vector3f>(60, Eigen::Vector3f(10, -20, 30)), kTolerance), ends);
        QCOMPARE(translationKeyFramesPerCurve(std::vector<Eigen::Vector3f>(60, Eigen::Vector3f(1, 2, 3)), 1e-4), ends);
        // A slow turn about one axis: every interpolation reproduces it.
        QCOMPARE(rotationKeyFramesPerCurve(ramp(60, {0, 0, 0}, {0.5f, 0, 0}), kTolerance), ends);
        QCOMPARE(translationKeyFramesPerCurve(ramp(60, {0, 1, 2}, {10, 1, -2}), 1e-4), ends);
        // A curve that moves keeps its gaps to 64 frames; the still ones beside it keep their ends.
        std::vector<Eigen::Vector3f> wave;
        for (int f = 0; f < 2000; ++f)
            wave.emplace_back(1, 2, float(std::sin(f * 0.01)));
        const CurveKeyFrames keys = translationKeyFramesPerCurve(wave, 1e-4);
        QVERIFY(spansTheClip(keys, 2000));
        QCOMPARE(keys[0], (std::vector<int>{0, 1999}));
        QCOMPARE(keys[1], (std::vector<int>{0, 1999}));
        QVERIFY(keys[2].size() > 2);
        for (size_t k = 1; k < keys[2].size(); ++k)
            QVERIFY(keys[2][k] - keys[2][k - 1] <= 64);
    }

    void eachCurveKeepsItsOwnKeys()
    {
        // X turns fast and unevenly, Y slowly and linearly, Z not at all: X needs many keys, the others few.
        std::vector<Eigen::Vector3f> values;
        for (int f = 0; f < 120; ++f)
            values.emplace_back(float(30 * std::sin(f * 0.2)), float(0.01 * f), 5.0f);
        const CurveKeyFrames keys = rotationKeyFramesPerCurve(values, kTolerance);
        QVERIFY(spansTheClip(keys, 120));
        QVERIFY2(keys[0].size() > 20, qPrintable(QString::number(keys[0].size())));
        QVERIFY2(keys[1].size() < keys[0].size() / 2, qPrintable(QString::number(keys[1].size())));
        QCOMPARE(keys[2], (std::vector<int>{0, 119}));
        QVERIFY(worstError(values, keys) <= kTolerance);
    }

    void eachInterpolationIsHeldToTheTolerance()
    {
        // A 90-degree turn about X in 30 frames: linear in the angle and slerped exactly, but the
        // normalised linear quaternion (Blender) sags mid-way, so keys must stay.
        const std::vector<Eigen::Vector3f> turn = ramp(30, {0, 0, 0}, {90, 0, 0});
        const CurveKeyFrames keys = rotationKeyFramesPerCurve(turn, kTolerance);
        QVERIFY2(keys[0].size() > 2, qPrintable(QString::number(keys[0].size())));
        QVERIFY(worstError(turn, keys) <= kTolerance);
        const CurveKeyFrames endsOnly{std::vector<int>{0, 29}, std::vector<int>{0, 29}, std::vector<int>{0, 29}};
        QVERIFY(worstError(turn, endsOnly) > 100 * kTolerance); // the check itself sees the sag
        // Two angles at once: each linear in its Euler angle, yet the rotation is no slerp between the ends.
        const std::vector<Eigen::Vector3f> twoAxes = ramp(30, {0, 0, 0}, {40, 0, 40});
        const CurveKeyFrames twoKeys = rotationKeyFramesPerCurve(twoAxes, kTolerance);
        QVERIFY(twoKeys[0].size() > 2 || twoKeys[2].size() > 2);
        QVERIFY(worstError(twoAxes, twoKeys) <= kTolerance);
    }

    void roundingMovesValuesByHalfAStep()
    {
        const std::vector<Eigen::Vector3f> values{{0.1234567f, -45.678901f, 179.99f}, {1e-4f, -1e-4f, 0.0f}};
        const std::vector<Eigen::Vector3f> q = quantized(values, kStep);
        for (size_t f = 0; f < values.size(); ++f)
            for (int a = 0; a < 3; ++a) {
                QVERIFY(std::abs(double(q[f][a]) - double(values[f][a])) <= kStep / 2);
                QCOMPARE(std::fmod(double(q[f][a]), kStep), 0.0); // a multiple of the step: low mantissa bits zero
            }
        QCOMPARE(q[1], Eigen::Vector3f(0, 0, 0)); // noise below half a step is at rest
    }

    void realMotionIsRebuiltWithinTheTolerance()
    {
        Take take;
        LoadError error;
        QVERIFY(readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), take, error));
        qint64 frames = 0, kept = 0;
        for (int j = 0; j < take.skeleton.jointCount(); ++j) {
            const Joint &joint = take.skeleton.joint(j);
            if (!hasRotationChannel(joint))
                continue;
            EulerXyzTracker tracker;
            std::vector<Eigen::Vector3f> euler;
            for (int f = 0; f < take.motion.frameCount(); ++f)
                euler.push_back((tracker.next(channelRotation(joint, take.motion.row(f)).toRotationMatrix()) * 180.0 / M_PI).cast<float>());
            const std::vector<Eigen::Vector3f> written = quantized(euler, kStep);
            const CurveKeyFrames keys = rotationKeyFramesPerCurve(euler, kTolerance, &written);
            QVERIFY2(spansTheClip(keys, take.motion.frameCount()), qPrintable(joint.name));
            QVERIFY2(worstError(euler, keys, &written) <= kTolerance, qPrintable(joint.name));
            QCOMPARE(rotationKeyFramesPerCurve(euler, kTolerance, &written), keys); // deterministic
            frames += 3 * take.motion.frameCount();
            kept += qint64(keyCount(keys));
        }
        qInfo("13_29: %lld of %lld rotation keys kept (%.1f %%)", kept, frames, 100.0 * double(kept) / double(frames));
        QVERIFY(kept < frames * 95 / 100);
    }
};

QTEST_GUILESS_MAIN(TestCurveKeyReduction)
#include "tst_curvekeyreduction.moc"
