// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/take.h"
#include "takereader.h"

#include <Eigen/Core>
#include <QString>

struct aiScene;

namespace mocapcut {

/** What the reader learned about a file's conventions before converting its scene. */
struct AssimpConversion {
    int animationIndex = 0;
    double metersPerUnit = 1.0;                          ///< file units -> metres (FBX: UnitScaleFactor / 100)
    Eigen::Matrix3d toYUp = Eigen::Matrix3d::Identity(); ///< file axes -> MocapCut's right-handed Y-up axes
    /** FBX: Assimp gives key times in frames of the file's time mode, so one tick is one frame. */
    bool ticksAreFrames = false;
    QString formatName;                                  ///< "FBX", "glTF", "Collada"
};

/**
 * Turns an Assimp scene and one of its animations into a BVH-style Take.
 *
 * The skeleton is the node subtree AssimpSkeletonPicker chooses (every animated
 * node and mesh bone; static non-bone roots with one branch, such as the Blender
 * armature object, only place it). Leaf nodes under joints without meshes become
 * End Sites.
 *
 * As in BVH every joint has the identity rest orientation: offsets are the
 * node translations rotated into world rest axes, and a joint's channels hold
 * its rotation relative to that rest pose, L = Wp · Q(t) · Wj⁻¹ (Wp, Wj the
 * world rest rotations of parent and joint, Q(t) the keyed local rotation),
 * baked as Zrotation Xrotation Yrotation. So forward kinematics, the bone map
 * and BVH export treat these takes exactly like BVH ones. The root has six
 * channels; another joint gets position channels only when its keys translate it.
 * Uniform node scale is applied to the offsets; scale keys are ignored.
 *
 * Keys are sampled every frame from the first to the last key of the skeleton's
 * channels, so a file that keys one frame more than its source gives one row more.
 * Never throws; bounds every count by limits.
 */
class AssimpSceneConverter {
public:
    static bool convert(const aiScene &scene, const QString &path, const AssimpConversion &conversion,
                        const ReadLimits &limits, Take &out, LoadError &error);
};

} // namespace mocapcut
