// SPDX-License-Identifier: GPL-3.0-or-later
#include "curvekeyreduction.h"

#include <Eigen/Geometry>

#include <cmath>
#include <functional>

namespace mocapcut {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
// Growing a segment re-checks its frames, so a long still stretch costs its length squared:
// cap the gap between keys. On CMU 13_29 (bench_export) a cap of 512 made the reduction five
// times slower (196 ms against 37) for a file 0.03 % smaller.
constexpr int kMaxGap = 64;

/** Greedy scan: keys at 0 and n - 1, and wherever extending the current segment stops fitting. */
std::vector<int> keepWhile(int n, const std::function<bool(int from, int to)> &fits)
{
    std::vector<int> keys;
    if (n <= 0)
        return keys;
    keys.push_back(0);
    int from = 0;
    int to = 1;
    while (to < n - 1) {
        if (to + 1 - from <= kMaxGap && fits(from, to + 1)) {
            ++to;
        } else {
            keys.push_back(to);
            from = to;
            to = from + 1;
        }
    }
    if (n > 1)
        keys.push_back(n - 1);
    return keys;
}

Eigen::Vector3d toDouble(const Eigen::Vector3f &v) { return v.cast<double>(); }

} // namespace

Eigen::Matrix3d rotationOfEulerXyzDegrees(const Eigen::Vector3d &degrees)
{
    const Eigen::Vector3d r = degrees * kDegToRad;
    return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY())
            * Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

std::vector<int> rotationKeyFrames(const std::vector<Eigen::Vector3f> &exact, double toleranceDegrees,
                                   const std::vector<Eigen::Vector3f> *written)
{
    const std::vector<Eigen::Vector3f> &keys = written ? *written : exact;
    const int n = static_cast<int>(exact.size());
    auto quaternions = [](const std::vector<Eigen::Vector3f> &angles) {
        std::vector<Eigen::Quaterniond> q(angles.size());
        for (size_t f = 0; f < q.size(); ++f)
            q[f] = Eigen::Quaterniond(rotationOfEulerXyzDegrees(toDouble(angles[f])));
        return q;
    };
    const std::vector<Eigen::Quaterniond> q = quaternions(exact);
    const std::vector<Eigen::Quaterniond> qKeys = written ? quaternions(keys) : q;
    const double tolerance = toleranceDegrees * kDegToRad;
    return keepWhile(n, [&](int from, int to) {
        const Eigen::Vector3d a = toDouble(keys[static_cast<size_t>(from)]);
        const Eigen::Vector3d b = toDouble(keys[static_cast<size_t>(to)]);
        const Eigen::Quaterniond &qa = qKeys[static_cast<size_t>(from)];
        Eigen::Quaterniond qb = qKeys[static_cast<size_t>(to)];
        if (qa.dot(qb) < 0) // both importers interpolate the short way
            qb.coeffs() = -qb.coeffs();
        for (int f = from + 1; f < to; ++f) {
            const double t = double(f - from) / double(to - from);
            const Eigen::Vector3d e = a + t * (b - a);
            if ((e - toDouble(exact[static_cast<size_t>(f)])).cwiseAbs().maxCoeff() > toleranceDegrees)
                return false;
            const Eigen::Quaterniond &want = q[static_cast<size_t>(f)];
            if (qa.slerp(t, qb).angularDistance(want) > tolerance)
                return false;
            Eigen::Quaterniond linear;
            linear.coeffs() = (1 - t) * qa.coeffs() + t * qb.coeffs();
            if (linear.normalized().angularDistance(want) > tolerance)
                return false;
        }
        return true;
    });
}

std::vector<int> translationKeyFrames(const std::vector<Eigen::Vector3f> &exact, double tolerance,
                                      const std::vector<Eigen::Vector3f> *written)
{
    const std::vector<Eigen::Vector3f> &keys = written ? *written : exact;
    return keepWhile(static_cast<int>(exact.size()), [&](int from, int to) {
        const Eigen::Vector3d a = toDouble(keys[static_cast<size_t>(from)]);
        const Eigen::Vector3d b = toDouble(keys[static_cast<size_t>(to)]);
        for (int f = from + 1; f < to; ++f) {
            const double t = double(f - from) / double(to - from);
            if ((a + t * (b - a) - toDouble(exact[static_cast<size_t>(f)])).cwiseAbs().maxCoeff() > tolerance)
                return false;
        }
        return true;
    });
}

std::vector<Eigen::Vector3f> quantized(const std::vector<Eigen::Vector3f> &values, double step)
{
    std::vector<Eigen::Vector3f> out(values.size());
    for (size_t f = 0; f < values.size(); ++f)
        for (int a = 0; a < 3; ++a)
            out[f][a] = static_cast<float>(std::round(double(values[f][a]) / step) * step);
    return out;
}

} // namespace mocapcut
