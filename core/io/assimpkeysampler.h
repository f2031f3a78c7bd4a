// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

struct aiNodeAnim;

namespace mocapcut {

/**
 * Evaluates one Assimp node channel at increasing times (in ticks): linear
 * between position keys, slerp between rotation keys, the first/last key
 * outside the keyed range. Keys must be sorted by time (checkKeys() says
 * whether they are, and finite); times are asked for in increasing order, so
 * each key is visited once and sampling a whole take stays linear.
 */
class AssimpKeySampler {
public:
    /** channel may be null: then rest values are returned. */
    AssimpKeySampler(const aiNodeAnim *channel, const Eigen::Vector3d &restPosition,
                     const Eigen::Quaterniond &restRotation);

    Eigen::Vector3d position(double ticks);
    Eigen::Quaterniond rotation(double ticks);

    /** True when every key time and value is finite and times do not decrease. */
    static bool checkKeys(const aiNodeAnim &channel);
    /** True when all position keys are within tolerance of each other (a bone that does not translate). */
    static bool positionIsConstant(const aiNodeAnim &channel, double tolerance);
    /** True when neither positions nor rotations change over the keys. */
    static bool isConstant(const aiNodeAnim &channel, double positionTolerance);

private:
    const aiNodeAnim *mChannel;
    Eigen::Vector3d mRestPosition;
    Eigen::Quaterniond mRestRotation;
    unsigned mPositionCursor = 0;
    unsigned mRotationCursor = 0;
};

} // namespace mocapcut
