// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonemappresets.h"

namespace mocapcut {

namespace {

/** One convention: central bone (root, chest) and the arm and leg chains with an L/R pattern. */
BoneMapPreset preset(const char *id, const char *name, const char *root, const char *chest, const char *side,
                     const char *upperArm, const char *forearm, const char *hand, const char *thigh, const char *shin,
                     const char *foot, const char *left, const char *right)
{
    BoneMapPreset p;
    p.id = QString::fromLatin1(id);
    p.name = QString::fromLatin1(name);
    auto joint = [&](const char *s, const char *part) {
        return QString::fromLatin1(side).arg(QString::fromLatin1(s), QString::fromLatin1(part));
    };
    auto set = [&](FeatureBone b, const QString &from, const QString &to) { p.names[static_cast<size_t>(b)] = {from, to}; };
    for (const char *s : {left, right}) {
        const bool isLeft = s == left;
        set(isLeft ? FeatureBone::LeftUpperArm : FeatureBone::RightUpperArm, joint(s, upperArm), joint(s, forearm));
        set(isLeft ? FeatureBone::LeftForearm : FeatureBone::RightForearm, joint(s, forearm), joint(s, hand));
        set(isLeft ? FeatureBone::LeftThigh : FeatureBone::RightThigh, joint(s, thigh), joint(s, shin));
        set(isLeft ? FeatureBone::LeftShin : FeatureBone::RightShin, joint(s, shin), joint(s, foot));
    }
    set(FeatureBone::Central, QString::fromLatin1(root), QString::fromLatin1(chest));
    return p;
}

/** "mixamorig:LeftArm" -> "leftarm": what two spellings of a joint name must share. */
QString nameKey(const QString &name)
{
    const int colon = name.lastIndexOf(QLatin1Char(':'));
    return (colon >= 0 ? name.mid(colon + 1) : name).toLower();
}

} // namespace

const std::vector<BoneMapPreset> &boneMapPresets()
{
    static const std::vector<BoneMapPreset> presets{
        preset("cmu", "CMU / cgspeed", "Hips", "Spine1", "%1%2", "Arm", "ForeArm", "Hand", "UpLeg", "Leg", "Foot", "Left", "Right"),
        preset("mixamo", "Mixamo", "Hips", "Spine2", "%1%2", "Arm", "ForeArm", "Hand", "UpLeg", "Leg", "Foot", "Left", "Right"),
        preset("biovision", "Biovision / MotionBuilder", "Hips", "Chest", "%1%2", "UpArm", "LowArm", "Hand", "UpLeg", "LowLeg", "Foot",
               "Left", "Right"),
        preset("poser", "DAZ / Poser", "hip", "chest", "%1%2", "Shldr", "ForeArm", "Hand", "Thigh", "Shin", "Foot", "l", "r"),
    };
    return presets;
}

BoneMapNames resolvePreset(const Skeleton &skeleton, const BoneMapPreset &preset)
{
    BoneMapNames out = preset.names;
    auto resolve = [&](QString &name) {
        const QString key = nameKey(name);
        for (const Joint &j : skeleton.joints())
            if (!j.isEndSite && nameKey(j.name) == key) {
                name = j.name;
                return;
            }
    };
    for (auto &[from, to] : out) {
        resolve(from);
        resolve(to);
    }
    return out;
}

BoneMapNames boneMapNames(const Skeleton &skeleton, const BoneMap &map)
{
    BoneMapNames out;
    for (size_t b = 0; b < map.bones.size(); ++b) {
        const BoneRef &ref = map.bones[b];
        if (ref.isValid() && ref.from < skeleton.jointCount() && ref.to < skeleton.jointCount())
            out[b] = {skeleton.joint(ref.from).name, skeleton.joint(ref.to).name};
    }
    return out;
}

} // namespace mocapcut
