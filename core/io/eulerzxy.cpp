// SPDX-License-Identifier: GPL-3.0-or-later
#include "eulerzxy.h"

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

Eigen::Vector3d eulerZxy(const Eigen::Matrix3d &r)
{
    // R = Rz(a) Rx(b) Ry(c): R(2,1) = sin b, R(0,1) = -sin a cos b, R(1,1) = cos a cos b,
    // R(2,0) = -cos b sin c, R(2,2) = cos b cos c.
    const double cb = std::hypot(r(0, 1), r(1, 1));
    const double b = std::atan2(r(2, 1), cb);
    if (cb > 1e-9)
        return {std::atan2(-r(0, 1), r(1, 1)), b, std::atan2(-r(2, 0), r(2, 2))};
    // Gimbal lock: only a ± c is defined; put it all into a.
    return {std::atan2(r(1, 0), r(0, 0)), b, 0.0};
}

Eigen::Vector3d EulerZxyTracker::next(const Eigen::Matrix3d &r)
{
    Eigen::Vector3d e = eulerZxy(r);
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
