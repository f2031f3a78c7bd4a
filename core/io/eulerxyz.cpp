// SPDX-License-Identifier: GPL-3.0-or-later
#include "eulerxyz.h"

#include <cmath>

namespace mocapcut {

namespace {

constexpr double kPi = 3.14159265358979323846;

/** x moved by a multiple of 2*pi to be as close as possible to reference. */
double unwrapNear(double x, double reference)
{
    return x + 2.0 * kPi * std::round((reference - x) / (2.0 * kPi));
}

} // namespace

Eigen::Vector3d eulerXyz(const Eigen::Matrix3d &r)
{
    // R = Rz(c) Ry(b) Rx(a): R(2,0) = -sin b, R(2,1) = cos b sin a, R(2,2) = cos b cos a,
    // R(1,0) = sin c cos b, R(0,0) = cos c cos b.
    const double cb = std::hypot(r(0, 0), r(1, 0));
    const double b = std::atan2(-r(2, 0), cb);
    if (cb > 1e-9)
        return {std::atan2(r(2, 1), r(2, 2)), b, std::atan2(r(1, 0), r(0, 0))};
    // Gimbal lock: only a ± c is defined; put it all into c (R(0,1) = -sin c, R(1,1) = cos c when a = 0).
    return {0.0, b, std::atan2(-r(0, 1), r(1, 1))};
}

Eigen::Vector3d EulerXyzTracker::next(const Eigen::Matrix3d &r)
{
    Eigen::Vector3d e = eulerXyz(r);
    if (mHasPrevious) {
        const Eigen::Vector3d alt(e[0] + kPi, kPi - e[1], e[2] + kPi);
        Eigen::Vector3d best = e;
        double bestDistance = 1e300;
        for (const Eigen::Vector3d &cand : {e, alt}) {
            Eigen::Vector3d u;
            for (int i = 0; i < 3; ++i)
                u[i] = unwrapNear(cand[i], mPrevious[i]);
            const double d = (u - mPrevious).cwiseAbs().sum();
            if (d < bestDistance) {
                bestDistance = d;
                best = u;
            }
        }
        e = best;
    }
    mPrevious = e;
    mHasPrevious = true;
    return e;
}

} // namespace mocapcut
