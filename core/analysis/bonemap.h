#pragma once

#include "model/skeleton.h"

#include <QString>
#include <QStringList>
#include <array>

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
                               const std::array<std::pair<QString, QString>, kFeatureBoneCount> &names);

} // namespace mocapcut
