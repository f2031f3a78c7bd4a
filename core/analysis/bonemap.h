// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/bonemap.h"
#include "model/skeleton.h"

#include <QString>
#include <QStringList>
#include <array>

namespace mocapcut {

struct BoneMapResult {
    BoneMap map;
    QStringList missing;   ///< translated names of the bones that could not be found
    QString message;       ///< empty on success, otherwise says which bones and how to map them
    bool ok() const { return message.isEmpty(); }
};

/** Finds the feature bones from joint names (CMU/cgspeed, Motion Analysis, Mixamo, Biped, Poser, ...). */
BoneMapResult detectBoneMap(const Skeleton &skeleton);

/**
 * Builds a map from joint names given per feature bone (from, to); used for the
 * user's override and the project file. Unknown names are reported in the result.
 */
BoneMapResult boneMapFromNames(const Skeleton &skeleton,
                               const BoneMapNames &names);

} // namespace mocapcut
