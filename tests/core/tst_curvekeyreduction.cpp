// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the key reduction of the FBX export: the frames it keeps span the clip, every
// frame it drops is rebuilt within the tolerance by each way importers interpolate (Euler
// angles linearly, quaternions slerped, quaternions interpolated linearly), and on a real
// take it drops keys where the motion is smooth or still.
#include "io/channelpose.h"
#include "io/curvekeyreduction.h"
#include "io/eulerxyz.h"
#include "io/takereader.h"

#include <Eigen/Geometry>
#include <QTest>
#include <cmath>

using namespace mocapcut;

namespace {

constexpr double kTolerance = 0.004; // degrees, as the FBX export
constexpr double kStep = 1.0 / 512.0; // the FBX export's rounding of key values

std::vector<Eigen::Vector3f> ramp(int frames, const Eigen::Vector3f &from, const Eigen::Vector3f &to)
{
    std::vector<Eigen::Vector3f> out;
    for (int f = 0; f < frames; ++f)
        out.push_back(from + (to - from) * (float(f) / float(frames - 1)));
    return out;
}

Eigen::Quaterniond quaternionOf(const Eigen::Vector3f &degrees) { return Eigen::Quaterniond(rotationOfEulerXyzDegrees(degrees.cast<double>())); }

/**
 * The largest error, in degrees, of the three interpolations between the keys' written
 * values at every frame, against the frames' exact values (written the same when not given).
 */
double worstError(const std::vector<Eigen::Vector3f> &values, const std::vector<int> &keys, const std::vector<Eigen::Vector3f> *writtenValues = nullptr)
{
    const std::vector<Eigen::Vector3f> &written = writtenValues ? *writtenValues : values;
    double worst = 0;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        const int a = keys[k], b = keys[k + 1];
        const Eigen::Quaterniond qa = quaternionOf(written[size_t(a)]);
        Eigen::Quaterniond qb = quaternionOf(written[size_t(b)]);
        if (qa.dot(qb) < 0)
            qb.coeffs() = -qb.coeffs();
        for (int f = a; f <= b; ++f) {
            const double t = double(f - a) / double(b - a);
            const Eigen::Vector3d e = written[size_t(a)].cast<double>() + t * (written[size_t(b)] - written[size_t(a)]).cast<double>();
            worst = std::max(worst, (e - values[size_t(f)].cast<double>()).cwiseAbs().maxCoeff());
            const Eigen::Quaterniond want = quaternionOf(values[size_t(f)]);
            worst = std::max(worst, qa.slerp(t, qb).angularDistance(want) * 180.0 / M_PI);
            Eigen::Quaterniond linear;
            linear.coeffs() = (1 - t) * qa.coeffs() + t * qb.coeffs();
            worst = std::max(worst, linear.normalized().angularDistance(want) * 180.0 / M_PI);
        }
    }
    return worst;
}

} // namespace

class TestCurveKeyReduction : public QObject {
    Q_OBJECT

private slots:
    void shortCurvesKeepEveryFrame()
    {
        QCOMPARE(rotationKeyFrames({}, kTolerance), std::vector<int>{});
        QCOMPARE(rotationKeyFrames({Eigen::Vector3f(1, 2, 3)}, kTolerance), std::vector<int>{0});
        QCOMPARE(rotationKeyFrames({Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(1, 2, 3)}, kTolerance), (std::vector<int>{0, 1}));
        QCOMPARE(translationKeyFrames({Eigen::Vector3f(1, 2, 3)}, 1e-5), std::vector<int>{0});
    }

    void stillAndLinearStretchesKeepTheirEnds()
    {
        // Still: only the first and last frame, so the curve still spans the clip.
        QCOMPARE(rotationKeyFrames(std::vector<Eigen::Vector3f>(60, Eigen::Vector3f(10, -20, 30)), kTolerance), (std::vector<int>{0, 59}));
        // A slow turn about one axis: every interpolation reproduces it.
        QCOMPARE(rotationKeyFrames(ramp(60, {0, 0, 0}, {0.5f, 0, 0}), kTolerance), (std::vector<int>{0, 59}));
        QCOMPARE(translationKeyFrames(ramp(60, {0, 1, 2}, {10, 1, -2}), 1e-4), (std::vector<int>{0, 59}));
        // A long still stretch is cut into segments of at most 64 frames.
        const std::vector<int> keys = translationKeyFrames(std::vector<Eigen::Vector3f>(2000, Eigen::Vector3f(1, 2, 3)), 1e-4);
        QCOMPARE(keys.front(), 0);
        QCOMPARE(keys.back(), 1999);
        for (size_t k = 1; k < keys.size(); ++k)
            QVERIFY(keys[k] - keys[k - 1] <= 64);
    }

    void eachInterpolationIsHeldToTheTolerance()
    {
        // A 90-degree turn about X in 30 frames: linear in the angle and slerped exactly, but the
        // normalised linear quaternion (Blender) sags mid-way, so keys must stay.
        const std::vector<Eigen::Vector3f> turn = ramp(30, {0, 0, 0}, {90, 0, 0});
        const std::vector<int> keys = rotationKeyFrames(turn, kTolerance);
        QVERIFY2(keys.size() > 2, qPrintable(QString::number(keys.size())));
        QVERIFY(worstError(turn, keys) <= kTolerance);
        // Two angles at once: linear in the Euler angles, yet not a slerp between the ends.
        const std::vector<Eigen::Vector3f> twoAxes = ramp(30, {0, 0, 0}, {40, 0, 40});
        const std::vector<int> twoKeys = rotationKeyFrames(twoAxes, kTolerance);
        QVERIFY(twoKeys.size() > 2);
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
            const std::vector<int> keys = rotationKeyFrames(euler, kTolerance, &written);
            QCOMPARE(keys.front(), 0);
            QCOMPARE(keys.back(), take.motion.frameCount() - 1);
            for (size_t k = 1; k < keys.size(); ++k)
                QVERIFY(keys[k] > keys[k - 1]);
            QVERIFY2(worstError(euler, keys, &written) <= kTolerance, qPrintable(joint.name));
            QCOMPARE(rotationKeyFrames(euler, kTolerance, &written), keys); // deterministic
            frames += take.motion.frameCount();
            kept += qint64(keys.size());
        }
        qInfo("13_29: %lld of %lld rotation keys kept (%.1f %%)", kept, frames, 100.0 * double(kept) / double(frames));
        QVERIFY(kept < frames);
    }
};

QTEST_GUILESS_MAIN(TestCurveKeyReduction)
#include "tst_curvekeyreduction.moc"
