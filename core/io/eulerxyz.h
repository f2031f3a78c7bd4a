// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "eulercontinuity.h"

#include <Eigen/Core>

namespace mocapcut {

/** Euler angles (a, b, c) with R = Rz(c)·Ry(b)·Rx(a), b in [-pi/2, pi/2]. */
Eigen::Vector3d eulerXyz(const Eigen::Matrix3d &r);

/**
 * Turns a sequence of rotation matrices into FBX's default Euler angles (eEulerXYZ:
 * X applied first, R = Rz(c)·Ry(b)·Rx(a)) that stay continuous from one call to the
 * next: of the two triples of a rotation the one nearer the previous frame is taken,
 * each angle unwrapped by whole turns, so curves do not jump by 360° and importers
 * that interpolate the curves between keys stay on the captured path.
 */
using EulerXyzTracker = ContinuousEuler<eulerXyz>;

} // namespace mocapcut
