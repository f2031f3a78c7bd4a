// SPDX-License-Identifier: GPL-3.0-or-later
#include "eulercontinuity.h"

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

Eigen::Vector3d nearestEquivalentEuler(const Eigen::Vector3d &e, const Eigen::Vector3d &previous)
{
    const Eigen::Vector3d alt(e[0] + kPi, kPi - e[1], e[2] + kPi);
    Eigen::Vector3d best = e;
    double bestDistance = 1e300;
    for (const Eigen::Vector3d &cand : {e, alt}) {
        Eigen::Vector3d u;
        for (int i = 0; i < 3; ++i)
            u[i] = unwrapNear(cand[i], previous[i]);
        const double d = (u - previous).cwiseAbs().sum();
        if (d < bestDistance) {
            bestDistance = d;
            best = u;
        }
    }
    return best;
}

} // namespace mocapcut
