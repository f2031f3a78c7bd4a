// SPDX-License-Identifier: GPL-3.0-or-later
#include "curvekeyreduction.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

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

bool isConstant(const std::vector<Eigen::Vector3f> &values, Eigen::Index component)
{
    for (const Eigen::Vector3f &v : values)
        if (v[component] != values.front()[component])
            return false;
    return true;
}

/** One curve's keys: every dropped frame of the component within tolerance of linear interpolation. */
std::vector<int> componentKeys(const std::vector<Eigen::Vector3f> &exact, const std::vector<Eigen::Vector3f> &written,
                               Eigen::Index component, double tolerance)
{
    const int n = static_cast<int>(exact.size());
    if (n > 1 && isConstant(written, component))
        return {0, n - 1};
    return keepWhile(n, [&](int from, int to) {
        const double a = written[static_cast<size_t>(from)][component];
        const double b = written[static_cast<size_t>(to)][component];
        for (int f = from + 1; f < to; ++f) {
            const double t = double(f - from) / double(to - from);
            if (std::abs(a + t * (b - a) - double(exact[static_cast<size_t>(f)][component])) > tolerance)
                return false;
        }
        return true;
    });
}

/** A curve's value at every frame, its keys' written values interpolated linearly between them. */
std::vector<double> evaluated(const std::vector<int> &keys, const std::vector<Eigen::Vector3f> &written, Eigen::Index component)
{
    std::vector<double> out(written.size());
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        const int from = keys[k], to = keys[k + 1];
        const double a = written[static_cast<size_t>(from)][component];
        const double b = written[static_cast<size_t>(to)][component];
        for (int f = from; f <= to; ++f)
            out[static_cast<size_t>(f)] = a + double(f - from) / double(to - from) * (b - a);
    }
    if (keys.size() == 1)
        out[0] = written[0][component];
    return out;
}

} // namespace

Eigen::Matrix3d rotationOfEulerXyzDegrees(const Eigen::Vector3d &degrees)
{
    const Eigen::Vector3d r = degrees * kDegToRad;
    return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY())
            * Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

CurveKeyFrames rotationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double toleranceDegrees,
                                         const std::vector<Eigen::Vector3f> *written)
{
    const std::vector<Eigen::Vector3f> &values = written ? *written : exact;
    const int n = static_cast<int>(exact.size());
    CurveKeyFrames keys;
    for (size_t c = 0; c < keys.size(); ++c)
        keys[c] = componentKeys(exact, values, c, toleranceDegrees);
    if (n < 3)
        return keys;
    std::vector<Eigen::Quaterniond> want(exact.size());
    for (size_t f = 0; f < exact.size(); ++f)
        want[f] = Eigen::Quaterniond(rotationOfEulerXyzDegrees(toDouble(exact[f])));
    const double tolerance = toleranceDegrees * kDegToRad;
    // Each pass adds a key at every frame that fails; a frame that is a key of all three curves
    // is not checked again (it holds its written values), so the passes end.
    for (;;) {
        std::array<std::vector<double>, 3> curve;
        std::vector<char> keyCount(exact.size(), 0);
        for (size_t c = 0; c < curve.size(); ++c) {
            curve[c] = evaluated(keys[c], values, c);
            for (int f : keys[c])
                ++keyCount[static_cast<size_t>(f)];
        }
        std::vector<Eigen::Quaterniond> rebuilt(exact.size());
        for (size_t f = 0; f < exact.size(); ++f)
            rebuilt[f] = Eigen::Quaterniond(rotationOfEulerXyzDegrees(Eigen::Vector3d(curve[0][f], curve[1][f], curve[2][f])));
        // A failing frame becomes a key of the curve that is furthest from its exact angle there
        // and is not a key there yet.
        std::array<std::vector<int>, 3> failing;
        int previous = 0; // the last time of the union before f
        for (int f = 1; f < n - 1; ++f) {
            const size_t i = static_cast<size_t>(f);
            if (keyCount[i] == 3) {
                previous = f;
                continue;
            }
            bool fails = rebuilt[i].angularDistance(want[i]) > tolerance;
            for (size_t c = 0; c < curve.size() && !fails; ++c)
                fails = std::abs(curve[c][i] - double(exact[i][c])) > toleranceDegrees;
            if (!fails && keyCount[i] == 0) {
                int next = f + 1;
                while (keyCount[static_cast<size_t>(next)] == 0)
                    ++next;
                const Eigen::Quaterniond &qa = rebuilt[static_cast<size_t>(previous)];
                Eigen::Quaterniond qb = rebuilt[static_cast<size_t>(next)];
                if (qa.dot(qb) < 0)
                    qb.coeffs() = -qb.coeffs();
                const double t = double(f - previous) / double(next - previous);
                Eigen::Quaterniond linear;
                linear.coeffs() = (1 - t) * qa.coeffs() + t * qb.coeffs();
                fails = qa.slerp(t, qb).angularDistance(want[i]) > tolerance || linear.normalized().angularDistance(want[i]) > tolerance;
            }
            if (fails) {
                size_t worst = 0;
                double worstError = -1;
                for (size_t c = 0; c < keys.size(); ++c) {
                    const std::vector<int> &k = keys[c];
                    if (std::binary_search(k.begin(), k.end(), f))
                        continue;
                    const double e = std::abs(curve[c][i] - double(exact[i][c]));
                    if (e > worstError) {
                        worstError = e;
                        worst = c;
                    }
                }
                failing[worst].push_back(f);
            }
            if (keyCount[i] > 0)
                previous = f;
        }
        if (failing[0].empty() && failing[1].empty() && failing[2].empty())
            return keys;
        for (size_t c = 0; c < 3; ++c) {
            std::vector<int> merged;
            merged.reserve(keys[c].size() + failing[c].size());
            std::set_union(keys[c].begin(), keys[c].end(), failing[c].begin(), failing[c].end(), std::back_inserter(merged));
            keys[c] = std::move(merged);
        }
    }
}

CurveKeyFrames translationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double tolerance,
                                            const std::vector<Eigen::Vector3f> *written)
{
    const std::vector<Eigen::Vector3f> &values = written ? *written : exact;
    CurveKeyFrames keys;
    for (size_t c = 0; c < keys.size(); ++c)
        keys[c] = componentKeys(exact, values, c, tolerance);
    return keys;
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
