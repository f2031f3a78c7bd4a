// SPDX-License-Identifier: GPL-3.0-or-later
#include "eulerxyz.h"

#include <cmath>

namespace mocapcut {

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

} // namespace mocapcut
