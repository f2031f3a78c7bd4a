// SPDX-License-Identifier: GPL-3.0-or-later
#include "eulerzxy.h"

#include <cmath>

namespace mocapcut {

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

} // namespace mocapcut
