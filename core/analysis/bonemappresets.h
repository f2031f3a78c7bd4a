// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/bonemap.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * Joint names of the feature bones in a naming convention studios meet (CMU/cgspeed,
 * Mixamo, Biovision/MotionBuilder, DAZ/Poser), for the bone-mapping dialog's presets
 * and for files whose names the automatic map does not know.
 */
struct BoneMapPreset {
    QString id;      ///< stable ("cmu", "mixamo", "biovision", "poser")
    QString name;    ///< shown to the user (a convention's own name, not translated)
    BoneMapNames names;
};

/** Every preset, in menu order. */
const std::vector<BoneMapPreset> &boneMapPresets();

/**
 * The preset's joints as this skeleton spells them: names match ignoring case and a
 * namespace prefix ("mixamorig:LeftArm", "mixamorig1:LeftArm" for "LeftArm"). Joints
 * the skeleton lacks keep the preset's name, so the result's message names them.
 */
BoneMapNames resolvePreset(const Skeleton &skeleton, const BoneMapPreset &preset);

/** The (from, to) joint names of a map's bones; empty names for bones it lacks. */
BoneMapNames boneMapNames(const Skeleton &skeleton, const BoneMap &map);

} // namespace mocapcut
