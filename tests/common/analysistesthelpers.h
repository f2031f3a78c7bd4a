// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers for the analysis tests (core/analysis): skeletons built in code.

#include "model/skeleton.h"

#include <QString>
#include <vector>

namespace mocapcut::testing {

/** One joint of a skeleton spec: name, parent name (empty for the root), offset. */
struct JointSpec {
    const char *name;
    const char *parent;
    double x, y, z;
    bool endSite = false;
};

/**
 * Builds a Skeleton from specs listed parents-first. The root gets 6 channels
 * (Xposition Yposition Zposition Zrotation Xrotation Yrotation), other joints
 * Zrotation Xrotation Yrotation, End Sites none.
 */
inline Skeleton makeSkeleton(const std::vector<JointSpec> &specs)
{
    std::vector<Joint> joints;
    for (const JointSpec &s : specs) {
        Joint j;
        j.name = QString::fromUtf8(s.name);
        j.offset = Eigen::Vector3d(s.x, s.y, s.z);
        j.isEndSite = s.endSite;
        const QString parent = QString::fromUtf8(s.parent);
        for (size_t k = 0; k < joints.size() && !parent.isEmpty(); ++k)
            if (joints[k].name == parent)
                j.parent = static_cast<int>(k);
        if (!s.endSite) {
            if (j.parent < 0)
                j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
            j.channels.insert(j.channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
        }
        joints.push_back(j);
    }
    return Skeleton(joints);
}

/**
 * A CMU/cgspeed-like humanoid (Y up, T-pose: arms along +-X, legs down -Y):
 * Hips, LeftUpLeg/LeftLeg/LeftFoot, Spine/Spine1, LeftShoulder/LeftArm/LeftForeArm/LeftHand...
 */
inline Skeleton makeTPoseHumanoid()
{
    return makeSkeleton({
        {"Hips", "", 0, 17, 0},
        {"LeftUpLeg", "Hips", 1.5, -1, 0},
        {"LeftLeg", "LeftUpLeg", 0, -7.5, 0},
        {"LeftFoot", "LeftLeg", 0, -7.5, 0},
        {"LeftFoot_End", "LeftFoot", 0, -0.5, 2, true},
        {"RightUpLeg", "Hips", -1.5, -1, 0},
        {"RightLeg", "RightUpLeg", 0, -7.5, 0},
        {"RightFoot", "RightLeg", 0, -7.5, 0},
        {"RightFoot_End", "RightFoot", 0, -0.5, 2, true},
        {"Spine", "Hips", 0, 2, 0},
        {"Spine1", "Spine", 0, 2, 0},
        {"Neck", "Spine1", 0, 1.5, 0},
        {"Neck_End", "Neck", 0, 2, 0, true},
        {"LeftShoulder", "Spine1", 0, 0, 0},
        {"LeftArm", "LeftShoulder", 3, 0.5, 0},
        {"LeftForeArm", "LeftArm", 5, 0, 0},
        {"LeftHand", "LeftForeArm", 3.5, 0, 0},
        {"LeftHand_End", "LeftHand", 1, 0, 0, true},
        {"RightShoulder", "Spine1", 0, 0, 0},
        {"RightArm", "RightShoulder", -3, 0.5, 0},
        {"RightForeArm", "RightArm", -5, 0, 0},
        {"RightHand", "RightForeArm", -3.5, 0, 0},
        {"RightHand_End", "RightHand", -1, 0, 0, true},
    });
}

} // namespace mocapcut::testing
