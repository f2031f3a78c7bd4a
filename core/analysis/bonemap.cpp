// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonemap.h"

#include <QCoreApplication>
#include <QList>

#include <algorithm>
#include <limits>

namespace mocapcut {

namespace {

enum class Side { None, Left, Right };

/**
 * The joint roles the feature needs. A limb bone runs from a "start" role to the
 * next role down the chain (shoulder -> elbow -> wrist, hip -> knee -> ankle).
 */
enum class Role { None, Shoulder, Elbow, Wrist, Hip, Knee, Ankle, Root, Chest };

struct Synonym {
    const char *key;
    Role role;
    int priority; ///< lower wins when several joints of a side match a role
};

// Keys are normalised names without side marker (see normalise()). Sources:
// CMU/cgspeed, LaFAN1, Bandai Namco, Mixamo, SFU, Xia (LeftArm/LeftForeArm/LeftHand,
// LeftUpLeg/LeftLeg/LeftFoot), Motion Analysis (LeftUpArm/LeftLowArm, LeftLowLeg),
// 3ds Max Biped (L UpperArm/L Forearm/L Thigh/L Calf), Poser (lShldr/lForeArm/lThigh/lShin),
// CMU ASF (lhumerus/lradius/lwrist, lfemur/ltibia/lfoot), Kinect-like (ShoulderLeft, ElbowLeft...).
// "shoulder" and "hip" are fallbacks: in most skeletons "LeftShoulder" is the clavicle
// and "LHipJoint" the pelvis bone, so a better name on the same side wins.
const Synonym kSynonyms[] = {
    {"arm", Role::Shoulder, 0}, {"upperarm", Role::Shoulder, 0}, {"uparm", Role::Shoulder, 0},
    {"shldr", Role::Shoulder, 0}, {"humerus", Role::Shoulder, 0}, {"uprarm", Role::Shoulder, 0},
    {"shoulder", Role::Shoulder, 1},
    {"forearm", Role::Elbow, 0}, {"lowarm", Role::Elbow, 0}, {"lowerarm", Role::Elbow, 0},
    {"elbow", Role::Elbow, 0}, {"radius", Role::Elbow, 0}, {"lwrarm", Role::Elbow, 0},
    {"hand", Role::Wrist, 0}, {"wrist", Role::Wrist, 0},
    {"upleg", Role::Hip, 0}, {"upperleg", Role::Hip, 0}, {"thigh", Role::Hip, 0},
    {"femur", Role::Hip, 0}, {"uprleg", Role::Hip, 0}, {"hip", Role::Hip, 1},
    {"leg", Role::Knee, 0}, {"lowleg", Role::Knee, 0}, {"lowerleg", Role::Knee, 0},
    {"shin", Role::Knee, 0}, {"calf", Role::Knee, 0}, {"knee", Role::Knee, 0},
    {"tibia", Role::Knee, 0}, {"lwrleg", Role::Knee, 0},
    {"foot", Role::Ankle, 0}, {"ankle", Role::Ankle, 0},
};
// Central-bone ends carry no side.
const Synonym kCentral[] = {
    {"hips", Role::Root, 0}, {"hip", Role::Root, 0}, {"pelvis", Role::Root, 0}, {"root", Role::Root, 1},
    {"chest", Role::Chest, 0}, {"thorax", Role::Chest, 0}, {"upperchest", Role::Chest, 1},
};
// Tokens that only say which rig or namespace a joint comes from.
const char *const kNoiseTokens[] = {"bip01", "bip001", "bip02", "bip", "mixamorig", "def", "jnt", "bn", "b", "j"};

struct NameInfo {
    Side side = Side::None;
    QString key;
};

const Synonym *findSynonym(const QString &key)
{
    for (const Synonym &s : kSynonyms)
        if (key == QLatin1String(s.key))
            return &s;
    return nullptr;
}

const Synonym *findCentral(const QString &key)
{
    for (const Synonym &s : kCentral)
        if (key == QLatin1String(s.key))
            return &s;
    return nullptr;
}

/** Splits "mixamorig:LeftForeArm" / "Bip01 L UpperArm" / "upper_arm.L" into lower-case words. */
QStringList tokens(QString name)
{
    const int colon = std::max(name.lastIndexOf(QLatin1Char(':')), name.lastIndexOf(QLatin1Char('|')));
    if (colon >= 0)
        name = name.mid(colon + 1);
    QStringList words;
    QString current;
    auto flush = [&] {
        if (!current.isEmpty())
            words << current.toLower();
        current.clear();
    };
    for (int i = 0; i < name.size(); ++i) {
        const QChar ch = name.at(i);
        if (!ch.isLetterOrNumber()) {
            flush();
            continue;
        }
        // camelCase boundary: "LeftUpLeg" -> Left Up Leg, "LHipJoint" -> L Hip Joint.
        if (ch.isUpper() && !current.isEmpty()) {
            const QChar prev = current.back();
            const bool nextLower = i + 1 < name.size() && name.at(i + 1).isLower();
            if (prev.isLower() || prev.isDigit() || (prev.isUpper() && nextLower))
                flush();
        }
        current += ch;
    }
    flush();
    QStringList result;
    for (const QString &w : words) {
        bool noise = false;
        for (const char *n : kNoiseTokens)
            noise = noise || w == QLatin1String(n);
        if (!noise)
            result << w;
    }
    return result;
}

Side sideOfWord(const QString &w)
{
    if (w == QLatin1String("l") || w == QLatin1String("left") || w == QLatin1String("lft"))
        return Side::Left;
    if (w == QLatin1String("r") || w == QLatin1String("right") || w == QLatin1String("rgt"))
        return Side::Right;
    return Side::None;
}

NameInfo normalise(const QString &name)
{
    QStringList words = tokens(name);
    NameInfo info;
    if (words.isEmpty())
        return info;
    if (words.size() > 1 && sideOfWord(words.front()) != Side::None) {
        info.side = sideOfWord(words.front());
        words.removeFirst();
    } else if (words.size() > 1 && sideOfWord(words.back()) != Side::None) {
        info.side = sideOfWord(words.back());
        words.removeLast();
    }
    info.key = words.join(QString());
    if (info.side != Side::None)
        return info;
    // Fused markers: "leftarm", "armleft", "lhumerus", "rthigh" (only when what is
    // left is a known limb name, so "lowerback" stays a spine joint).
    const struct { const char *text; Side side; } fused[] = {
        {"left", Side::Left}, {"right", Side::Right}, {"l", Side::Left}, {"r", Side::Right}};
    for (const auto &f : fused) {
        const QLatin1String marker(f.text);
        if (info.key.startsWith(marker) && findSynonym(info.key.mid(marker.size()))) {
            info.key = info.key.mid(marker.size());
            info.side = f.side;
            return info;
        }
        if (marker.size() > 1 && info.key.endsWith(marker)
            && findSynonym(info.key.left(info.key.size() - marker.size()))) {
            info.key.chop(marker.size());
            info.side = f.side;
            return info;
        }
    }
    return info;
}

struct NameMatcher {
    const Skeleton &skeleton;
    QList<NameInfo> infos; // per joint, indexed by the skeleton's int joint indices
    QList<int> depth;

    explicit NameMatcher(const Skeleton &s) : skeleton(s)
    {
        for (int j = 0; j < s.jointCount(); ++j) {
            infos.push_back(normalise(s.joint(j).name));
            const int p = s.joint(j).parent;
            depth.push_back(p >= 0 ? depth.at(p) + 1 : 0);
        }
    }

    /** Generations from ancestor a down to j, or -1 if a is not an ancestor of j. */
    int distance(int a, int j) const
    {
        int d = 0;
        for (int k = j; k >= 0; k = skeleton.joint(k).parent, ++d)
            if (k == a)
                return d;
        return -1;
    }

    /** Rest-pose vector from ancestor a to descendant j (sum of offsets). */
    Eigen::Vector3d restVector(int a, int j) const
    {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int k = j; k >= 0 && k != a; k = skeleton.joint(k).parent)
            v += skeleton.joint(k).offset;
        return v;
    }

    int priorityOf(int j, Role role, Side side) const
    {
        const NameInfo &info = infos.at(j);
        if (info.side != side)
            return -1;
        const Synonym *s = findSynonym(info.key);
        return s && s->role == role ? s->priority : -1;
    }

    /** Joints of this role and side, best name first. End Sites only when allowEndSite. */
    std::vector<int> joints(Role role, Side side, bool allowEndSite) const
    {
        std::vector<std::pair<int, int>> found; // (priority, joint)
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            if (skeleton.joint(j).isEndSite && !allowEndSite)
                continue;
            const int p = priorityOf(j, role, side);
            if (p >= 0)
                found.push_back({p * 10000 + depth.at(j), j});
        }
        std::sort(found.begin(), found.end());
        std::vector<int> result;
        for (const auto &f : found)
            result.push_back(f.second);
        return result;
    }

    /** Nearest descendant of `from` with the role that makes a bone of non-zero rest length. */
    int nearestBelow(int from, Role role, Side side, bool allowEndSite) const
    {
        int best = -1;
        int bestKey = std::numeric_limits<int>::max();
        for (int j : joints(role, side, allowEndSite)) {
            const int d = distance(from, j);
            if (d <= 0 || restVector(from, j).norm() <= 1e-9)
                continue;
            const int key = priorityOf(j, role, side) * 10000 + d;
            if (key < bestKey) {
                bestKey = key;
                best = j;
            }
        }
        return best;
    }

    /** shoulder->elbow->wrist (or hip->knee->ankle) for one side; fills what it can. */
    void chain(Side side, Role startRole, Role midRole, Role endRole, BoneRef &upper, BoneRef &lower) const
    {
        BoneRef bestUpper;
        for (int start : joints(startRole, side, false)) {
            const int mid = nearestBelow(start, midRole, side, false);
            if (mid < 0)
                continue;
            const int end = nearestBelow(mid, endRole, side, true);
            if (end >= 0) {
                upper = {start, mid};
                lower = {mid, end};
                return;
            }
            if (!bestUpper.isValid())
                bestUpper = {start, mid};
        }
        upper = bestUpper;
    }

    int lowestCommonAncestor(int a, int b) const
    {
        for (int k = a; k >= 0; k = skeleton.joint(k).parent)
            if (distance(k, b) >= 0)
                return k;
        return -1;
    }

    BoneRef central(const BoneMap &map) const
    {
        const int la = map.bone(FeatureBone::LeftUpperArm).from;
        const int ra = map.bone(FeatureBone::RightUpperArm).from;
        auto aboveArms = [&](int j) {
            return (la < 0 || distance(j, la) > 0) && (ra < 0 || distance(j, ra) > 0);
        };
        // Chest: a joint called so that carries both arms, else where the arms branch off.
        int chest = -1;
        int chestPriority = std::numeric_limits<int>::max();
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const NameInfo &info = infos.at(j);
            const Synonym *s = info.side == Side::None ? findCentral(info.key) : nullptr;
            if (s && s->role == Role::Chest && (la >= 0 || ra >= 0) && aboveArms(j) && s->priority < chestPriority) {
                chest = j;
                chestPriority = s->priority;
            }
        }
        if (chest < 0 && la >= 0 && ra >= 0)
            chest = lowestCommonAncestor(la, ra);
        if (chest < 0)
            return {};
        // Root: hips/pelvis above the chest, else the top of the hierarchy.
        // Best name wins ("pelvis" over a floor-level "root"), the topmost among equals.
        int root = -1;
        int rootPriority = std::numeric_limits<int>::max();
        for (int k = skeleton.joint(chest).parent; k >= 0; k = skeleton.joint(k).parent) {
            const NameInfo &info = infos.at(k);
            const Synonym *s = info.side == Side::None ? findCentral(info.key) : nullptr;
            if (s && s->role == Role::Root && restVector(k, chest).norm() > 1e-9 && s->priority <= rootPriority) {
                root = k;
                rootPriority = s->priority;
            }
        }
        if (root < 0) {
            for (int k = chest; k >= 0; k = skeleton.joint(k).parent)
                root = k;
        }
        if (root == chest || restVector(root, chest).norm() <= 1e-9)
            return {};
        return {root, chest};
    }

    QString style(const BoneMap &map) const
    {
        QString all;
        for (const Joint &j : skeleton.joints())
            all += j.name.toLower() + QLatin1Char('\n');
        if (all.contains(QLatin1String("mixamorig")))
            return QStringLiteral("Mixamo");
        if (all.contains(QLatin1String("bip01")) || all.contains(QLatin1String("bip001")))
            return QStringLiteral("3ds Max Biped");
        const int arm = map.bone(FeatureBone::LeftUpperArm).from;
        const QString key = arm >= 0 ? infos.at(arm).key : QString();
        if (key == QLatin1String("humerus"))
            return QStringLiteral("CMU ASF/AMC");
        if (key == QLatin1String("uparm"))
            return QStringLiteral("Motion Analysis");
        if (key == QLatin1String("shldr"))
            return QStringLiteral("Poser");
        if (key == QLatin1String("arm"))
            return all.contains(QLatin1String("lhipjoint")) ? QStringLiteral("CMU/cgspeed")
                                                             : QStringLiteral("CMU-like (LeftArm/LeftUpLeg)");
        return QStringLiteral("generic");
    }
};

/** What we look for, shown to the user when a bone is missing (example names are not translated). */
QString expectedJoints(FeatureBone b)
{
    const bool left = b == FeatureBone::LeftUpperArm || b == FeatureBone::LeftForearm
        || b == FeatureBone::LeftThigh || b == FeatureBone::LeftShin;
    const QString side = left ? QStringLiteral("Left") : QStringLiteral("Right");
    const QString s = left ? QStringLiteral("l") : QStringLiteral("r");
    const QString biped = left ? QStringLiteral("Bip01 L ") : QStringLiteral("Bip01 R ");
    switch (b) {
    case FeatureBone::LeftUpperArm:
    case FeatureBone::RightUpperArm:
        return QCoreApplication::translate("BoneMap", "a shoulder joint (%1) with an elbow joint below it")
            .arg(QStringLiteral("%1Arm, %1UpArm, %2Shldr, %2humerus, \"%3UpperArm\"").arg(side, s, biped));
    case FeatureBone::LeftForearm:
    case FeatureBone::RightForearm:
        return QCoreApplication::translate("BoneMap", "an elbow joint (%1) with a wrist joint below it (%2)")
            .arg(QStringLiteral("%1ForeArm, %1LowArm, %2radius, \"%3Forearm\"").arg(side, s, biped),
                 QStringLiteral("%1Hand, %2wrist").arg(side, s));
    case FeatureBone::LeftThigh:
    case FeatureBone::RightThigh:
        return QCoreApplication::translate("BoneMap", "a hip joint (%1) with a knee joint below it")
            .arg(QStringLiteral("%1UpLeg, %2Thigh, %2femur, \"%3Thigh\"").arg(side, s, biped));
    case FeatureBone::LeftShin:
    case FeatureBone::RightShin:
        return QCoreApplication::translate("BoneMap", "a knee joint (%1) with an ankle joint below it (%2)")
            .arg(QStringLiteral("%1Leg, %1LowLeg, %2Shin, %2tibia, \"%3Calf\"").arg(side, s, biped),
                 QStringLiteral("%1Foot, %2foot").arg(side, s));
    case FeatureBone::Central:
        return QCoreApplication::translate("BoneMap", "a root joint (%1) and a chest joint above it that carries both arms (%2)")
            .arg(QStringLiteral("Hips, hip, pelvis, root"), QStringLiteral("Chest, Spine1, thorax"));
    }
    return {};
}

void finish(BoneMapResult &result)
{
    QStringList lines;
    for (int b = 0; b < kFeatureBoneCount; ++b) {
        const auto bone = static_cast<FeatureBone>(b);
        if (result.map.bone(bone).isValid())
            continue;
        result.missing << featureBoneName(bone);
        lines << QCoreApplication::translate("BoneMap", "%1: expected %2").arg(featureBoneName(bone), expectedJoints(bone));
    }
    if (result.missing.isEmpty())
        return;
    result.message = QCoreApplication::translate(
                         "BoneMap",
                         "Could not find %n feature bone(s) from the joint names: %1. "
                         "Map them by hand: for each bone choose the joint nearer the root and the joint farther from it.\n%2",
                         nullptr, int(result.missing.size()))
                         .arg(result.missing.join(QLatin1String(", ")), lines.join(QLatin1Char('\n')));
}

} // namespace

BoneMapResult detectBoneMap(const Skeleton &skeleton)
{
    BoneMapResult result;
    const NameMatcher d(skeleton);
    BoneMap &m = result.map;
    d.chain(Side::Left, Role::Shoulder, Role::Elbow, Role::Wrist,
            m.bone(FeatureBone::LeftUpperArm), m.bone(FeatureBone::LeftForearm));
    d.chain(Side::Right, Role::Shoulder, Role::Elbow, Role::Wrist,
            m.bone(FeatureBone::RightUpperArm), m.bone(FeatureBone::RightForearm));
    d.chain(Side::Left, Role::Hip, Role::Knee, Role::Ankle,
            m.bone(FeatureBone::LeftThigh), m.bone(FeatureBone::LeftShin));
    d.chain(Side::Right, Role::Hip, Role::Knee, Role::Ankle,
            m.bone(FeatureBone::RightThigh), m.bone(FeatureBone::RightShin));
    m.bone(FeatureBone::Central) = d.central(m);
    m.style = d.style(m);
    finish(result);
    return result;
}

BoneMapResult boneMapFromNames(const Skeleton &skeleton,
                               const std::array<std::pair<QString, QString>, kFeatureBoneCount> &names)
{
    BoneMapResult result;
    result.map.style = QStringLiteral("override");
    QStringList problems;
    for (size_t b = 0; b < names.size(); ++b) {
        const auto bone = static_cast<FeatureBone>(b);
        const auto &[fromName, toName] = names[b];
        const int from = skeleton.indexOf(fromName);
        const int to = skeleton.indexOf(toName);
        BoneRef ref{from, to};
        if (ref.isValid()) {
            result.map.bone(bone) = ref;
            continue;
        }
        result.missing << featureBoneName(bone);
        if (from < 0)
            problems << QCoreApplication::translate("BoneMap", "%1: there is no joint \"%2\"")
                            .arg(featureBoneName(bone), fromName);
        if (to < 0)
            problems << QCoreApplication::translate("BoneMap", "%1: there is no joint \"%2\"")
                            .arg(featureBoneName(bone), toName);
        if (from >= 0 && from == to)
            problems << QCoreApplication::translate("BoneMap", "%1: both ends are the joint \"%2\"")
                            .arg(featureBoneName(bone), fromName);
    }
    if (!result.missing.isEmpty())
        result.message = QCoreApplication::translate(
                             "BoneMap", "The bone map names joints this skeleton does not have (%1). "
                                        "Choose existing joints for each bone:\n%2")
                             .arg(result.missing.join(QLatin1String(", ")), problems.join(QLatin1Char('\n')));
    return result;
}

} // namespace mocapcut
