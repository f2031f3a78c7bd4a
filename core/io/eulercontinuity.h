// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

namespace mocapcut {

/**
 * Of the Euler triples (a, b, c) that give the same rotation in a three-axis convention
 * whose middle angle lies in [-pi/2, pi/2] (XYZ, ZXY...): e itself and (a + pi, pi - b,
 * c + pi), each angle moved by whole turns, the one nearest previous (sum of absolute
 * differences). The Euler trackers use it so angle curves do not jump by 360 degrees or
 * flip to the other triple between frames.
 */
Eigen::Vector3d nearestEquivalentEuler(const Eigen::Vector3d &e, const Eigen::Vector3d &previous);

/**
 * Euler angles that stay continuous from one call to the next, for the convention that
 * Decompose computes (a function of a rotation matrix, middle angle in [-pi/2, pi/2]).
 */
template <Eigen::Vector3d (*Decompose)(const Eigen::Matrix3d &)>
class ContinuousEuler {
public:
    /** Angles in radians for r, continuous with the previous call. */
    Eigen::Vector3d next(const Eigen::Matrix3d &r)
    {
        const Eigen::Vector3d e = Decompose(r);
        mPrevious = mHasPrevious ? nearestEquivalentEuler(e, mPrevious) : e;
        mHasPrevious = true;
        return mPrevious;
    }

private:
    Eigen::Vector3d mPrevious = Eigen::Vector3d::Zero();
    bool mHasPrevious = false;
};

} // namespace mocapcut
