// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

namespace mocapcut {

/**
 * Turns a sequence of rotation matrices into FBX's default Euler angles (eEulerXYZ:
 * X applied first, R = Rz(c)·Ry(b)·Rx(a)) that stay continuous from one call to the
 * next: of the two triples of a rotation the one nearer the previous frame is taken,
 * each angle unwrapped by whole turns, so curves do not jump by 360° and importers
 * that interpolate the curves between keys stay on the captured path.
 */
class EulerXyzTracker {
public:
    /** Angles in radians (a, b, c) about X, Y, Z for r, continuous with the previous call. */
    Eigen::Vector3d next(const Eigen::Matrix3d &r);

private:
    Eigen::Vector3d mPrevious = Eigen::Vector3d::Zero();
    bool mHasPrevious = false;
};

/** Euler angles (a, b, c) with R = Rz(c)·Ry(b)·Rx(a), b in [-pi/2, pi/2]. */
Eigen::Vector3d eulerXyz(const Eigen::Matrix3d &r);

} // namespace mocapcut
