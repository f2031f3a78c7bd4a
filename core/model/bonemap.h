// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <array>
#include <utility>

namespace mocapcut {

/** The 8 limb bones of the paper's feature and the central bone Root->Chest. */
enum class FeatureBone {
    LeftUpperArm, LeftForearm, RightUpperArm, RightForearm,
    LeftThigh, LeftShin, RightThigh, RightShin,
    Central
};
constexpr int kLimbBoneCount = 8;
constexpr int kFeatureBoneCount = 9;

/** A bone as a vector from joint `from` (nearer the root) to joint `to`. */
struct BoneRef {
    int from = -1;
    int to = -1;
    bool isValid() const { return from >= 0 && to >= 0 && from != to; }
    bool operator==(const BoneRef &o) const { return from == o.from && to == o.to; }
};

/** Which joints make the 9 feature bones of a skeleton. */
struct BoneMap {
    std::array<BoneRef, kFeatureBoneCount> bones;
    QString style;  ///< detected naming convention ("CMU/cgspeed", "Mixamo", ...) or "override"

    const BoneRef &bone(FeatureBone b) const { return bones[static_cast<size_t>(b)]; }
    BoneRef &bone(FeatureBone b) { return bones[static_cast<size_t>(b)]; }
    bool isComplete() const;
    bool operator==(const BoneMap &o) const { return bones == o.bones; }
};

/** Translated display name of a feature bone ("left upper arm"). */
QString featureBoneName(FeatureBone b);
/** Stable identifier used in project files and the CLI ("leftUpperArm", ..., "central"). */
QString featureBoneId(FeatureBone b);

/** Joint names (from, to) per feature bone, as the user set them; stored in the project. */
using BoneMapNames = std::array<std::pair<QString, QString>, kFeatureBoneCount>;

} // namespace mocapcut
