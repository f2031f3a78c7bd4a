// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "eulercontinuity.h"

#include <Eigen/Core>

namespace mocapcut {

/** Euler angles (a, b, c) with R = Rz(a)·Rx(b)·Ry(c), b in [-pi/2, pi/2]. */
Eigen::Vector3d eulerZxy(const Eigen::Matrix3d &r);

/**
 * Turns a sequence of rotation matrices into BVH "Zrotation Xrotation Yrotation"
 * angles (intrinsic, R = Rz(a)·Rx(b)·Ry(c)) that stay continuous from one call to
 * the next: of the two Euler triples of a rotation, the one nearer the previous
 * frame is taken, each angle unwrapped by whole turns. Readers that sample
 * rotations (quaternions, matrices) bake them with one tracker per joint so curves
 * and later interpolation do not jump by 360°.
 */
using EulerZxyTracker = ContinuousEuler<eulerZxy>;

} // namespace mocapcut
