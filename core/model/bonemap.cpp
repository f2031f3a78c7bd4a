// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonemap.h"

#include <QCoreApplication>

#include <algorithm>

namespace mocapcut {

bool BoneMap::isComplete() const
{
    return std::all_of(bones.begin(), bones.end(), [](const BoneRef &b) { return b.isValid(); });
}

QString featureBoneName(FeatureBone b)
{
    switch (b) {
    case FeatureBone::LeftUpperArm: return QCoreApplication::translate("BoneMap", "left upper arm");
    case FeatureBone::LeftForearm: return QCoreApplication::translate("BoneMap", "left forearm");
    case FeatureBone::RightUpperArm: return QCoreApplication::translate("BoneMap", "right upper arm");
    case FeatureBone::RightForearm: return QCoreApplication::translate("BoneMap", "right forearm");
    case FeatureBone::LeftThigh: return QCoreApplication::translate("BoneMap", "left thigh");
    case FeatureBone::LeftShin: return QCoreApplication::translate("BoneMap", "left shin");
    case FeatureBone::RightThigh: return QCoreApplication::translate("BoneMap", "right thigh");
    case FeatureBone::RightShin: return QCoreApplication::translate("BoneMap", "right shin");
    case FeatureBone::Central: return QCoreApplication::translate("BoneMap", "central bone (root to chest)");
    }
    return {};
}

QString featureBoneId(FeatureBone b)
{
    switch (b) {
    case FeatureBone::LeftUpperArm: return QStringLiteral("leftUpperArm");
    case FeatureBone::LeftForearm: return QStringLiteral("leftForearm");
    case FeatureBone::RightUpperArm: return QStringLiteral("rightUpperArm");
    case FeatureBone::RightForearm: return QStringLiteral("rightForearm");
    case FeatureBone::LeftThigh: return QStringLiteral("leftThigh");
    case FeatureBone::LeftShin: return QStringLiteral("leftShin");
    case FeatureBone::RightThigh: return QStringLiteral("rightThigh");
    case FeatureBone::RightShin: return QStringLiteral("rightShin");
    case FeatureBone::Central: return QStringLiteral("central");
    }
    return {};
}

} // namespace mocapcut
