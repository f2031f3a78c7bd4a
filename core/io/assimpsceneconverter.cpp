// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimpsceneconverter.h"

#include "assimpkeysampler.h"
#include "assimpskeletonpicker.h"
#include "eulerzxy.h"

#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QFileInfo>
#include <QSet>
#include <cmath>
#include <vector>

namespace mocapcut {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct Placement {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    double scale = 1.0;
    bool nonUniform = false;
};

Placement decompose(const aiMatrix4x4 &m)
{
    aiVector3D s, p;
    aiQuaternion q;
    m.Decompose(s, q, p);
    Placement out;
    out.position = {p.x, p.y, p.z};
    out.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    if (!(out.rotation.squaredNorm() > 1e-12) || !out.position.allFinite())
        return Placement(); // a degenerate matrix: keep the node where its parent is
    out.rotation.normalize();
    const double mean = (std::abs(s.x) + std::abs(s.y) + std::abs(s.z)) / 3.0;
    out.scale = std::isfinite(mean) && mean > 1e-12 ? mean : 1.0;
    out.nonUniform = std::abs(std::abs(s.x) - mean) > 1e-3 * mean || std::abs(std::abs(s.y) - mean) > 1e-3 * mean
        || std::abs(std::abs(s.z) - mean) > 1e-3 * mean;
    return out;
}

/** One joint being built, with what sampling its channel needs. */
struct JointSource {
    int sceneIndex = -1;
    const aiNodeAnim *channel = nullptr;
    Placement rest;                                                 ///< the node's own transform
    Eigen::Matrix3d parentWorldRest = Eigen::Matrix3d::Identity(); ///< Wp
    Eigen::Matrix3d worldRest = Eigen::Matrix3d::Identity();       ///< Wj
    Eigen::Vector3d parentPosition = Eigen::Vector3d::Zero();      ///< root only: where its parent puts it
    double parentScale = 1.0;
    int positionColumn = -1;
    int rotationColumn = -1;
};


QString nodeName(const aiNode *node) { return QString::fromUtf8(node->mName.C_Str(), static_cast<int>(node->mName.length)); }

double snapFrameRate(double fps)
{
    static const double common[] = {23.976, 24, 25, 29.97, 30, 48, 50, 59.94, 60, 72, 90, 96, 100,
                                    119.88, 120, 144, 150, 180, 200, 240, 250, 300, 360, 480, 500, 960, 1000};
    // Key times are stored as float milliseconds (glTF) or a float rate (FBX custom rates):
    // near a common rate means within 0.02 %, well below the 0.1 % between 119.88 and 120.
    double best = fps, bestDistance = 2e-4;
    for (double c : common) {
        const double d = std::abs(fps - c) / c;
        if (d <= bestDistance) {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}

/** Smallest positive key interval in ticks over the given channels, or 0. */
double smallestKeyInterval(const std::vector<JointSource> &joints)
{
    double best = 0.0;
    auto scan = [&best](const auto *keys, unsigned count) {
        for (unsigned i = 1; i < count; ++i) {
            const double d = keys[i].mTime - keys[i - 1].mTime;
            if (d > 1e-9 && (best == 0.0 || d < best))
                best = d;
        }
    };
    for (const JointSource &j : joints) {
        if (!j.channel)
            continue;
        scan(j.channel->mPositionKeys, j.channel->mNumPositionKeys);
        scan(j.channel->mRotationKeys, j.channel->mNumRotationKeys);
    }
    return best;
}

/** The joints of a take being built, with what sampling each one needs. */
struct JointPlan {
    std::vector<Joint> joints;
    std::vector<JointSource> sources;
    int columns = 0;
    QStringList restPoseJoints; ///< joints without keys
    bool nonUniformScale = false;
};

/** The frame grid: frames samples from first, step ticks apart. */
struct FrameGrid {
    double first = 0;
    double step = 1;
    double fps = 0;
    int frames = 0;
    double ticksPerSecond = 0;
    bool denserThanTimeMode = false;
};

/** Where the skeleton's parent puts it, with folded nodes at their (constant) keyed pose. */
Placement skeletonPlacement(const AssimpSkeletonPicker &picker)
{
    auto localMatrix = [](const AssimpSkeletonPicker::Node &n) {
        if (!n.channel)
            return n.node->mTransformation;
        aiVector3D s, p;
        aiQuaternion q;
        n.node->mTransformation.Decompose(s, q, p);
        if (n.channel->mNumPositionKeys)
            p = n.channel->mPositionKeys[0].mValue;
        if (n.channel->mNumRotationKeys)
            q = n.channel->mRotationKeys[0].mValue;
        return aiMatrix4x4(s, q, p);
    };
    aiMatrix4x4 parentWorld;
    for (int a = picker.node(picker.root()).parent; a >= 0; a = picker.node(a).parent)
        parentWorld = localMatrix(picker.node(a)) * parentWorld;
    return decompose(parentWorld);
}

/** The joints in pre-order: nodes that lead to wanted ones, plus End Sites; false past maxJoints. */
bool planJoints(const AssimpSkeletonPicker &picker, const AssimpConversion &conversion, int maxJoints, JointPlan &plan)
{
    const int root = picker.root();
    const int end = picker.node(root).end;
    const Placement placement = skeletonPlacement(picker);
    plan.nonUniformScale = placement.nonUniform;
    // Baked exports (Blender's FBX) key every bone's translation with float noise; only a
    // change above 1e-5 of the skeleton's size is a translating joint worth position channels.
    double skeletonSize = 0;
    for (int i = root; i < end; ++i)
        if (picker.node(i).hasWanted)
            skeletonSize = std::max(skeletonSize, decompose(picker.node(i).node->mTransformation).position.norm());
    const double translationTolerance = 1e-5 * (skeletonSize > 0 ? skeletonSize : 1.0);
    const double unit = conversion.metersPerUnit > 0 && std::isfinite(conversion.metersPerUnit) ? conversion.metersPerUnit : 1.0;

    std::vector<int> jointOfNode(picker.nodes().size(), -1);
    QSet<QString> usedNames;
    for (int i = root; i < end; ++i) {
        const AssimpSkeletonPicker::Node &n = picker.node(i);
        const int parentJoint = i == root ? -1 : jointOfNode[static_cast<size_t>(n.parent)];
        if (i != root && parentJoint < 0)
            continue;
        const bool endSite = !n.hasWanted && n.node->mNumChildren == 0 && n.node->mNumMeshes == 0;
        if (!n.hasWanted && !endSite)
            continue;
        if (static_cast<int>(plan.joints.size()) >= maxJoints)
            return false;
        JointSource src;
        src.sceneIndex = i;
        src.channel = n.channel;
        src.rest = decompose(n.node->mTransformation);
        plan.nonUniformScale = plan.nonUniformScale || src.rest.nonUniform;
        if (parentJoint < 0) {
            src.parentWorldRest = placement.rotation.toRotationMatrix();
            src.parentPosition = placement.position;
            src.parentScale = placement.scale;
        } else {
            const JointSource &p = plan.sources[static_cast<size_t>(parentJoint)];
            src.parentWorldRest = p.worldRest;
            src.parentScale = p.parentScale * p.rest.scale;
        }
        src.worldRest = src.parentWorldRest * src.rest.rotation.toRotationMatrix();

        Joint joint;
        joint.name = nodeName(n.node);
        if (joint.name.isEmpty())
            joint.name = QStringLiteral("joint%1").arg(plan.joints.size());
        for (int k = 2; usedNames.contains(joint.name); ++k)
            joint.name = nodeName(n.node) + QStringLiteral("_%1").arg(k);
        usedNames.insert(joint.name);
        joint.parent = parentJoint;
        joint.isEndSite = endSite;
        joint.endSiteNamed = endSite;
        Eigen::Vector3d t = src.rest.position;
        if (n.channel && n.channel->mNumPositionKeys) {
            const aiVector3D &k = n.channel->mPositionKeys[0].mValue;
            t = Eigen::Vector3d(k.x, k.y, k.z);
        }
        joint.offset = unit * (conversion.toYUp * (src.parentPosition + src.parentScale * (src.parentWorldRest * t)));
        if (!endSite) {
            const bool translates = parentJoint < 0
                || (n.channel && !AssimpKeySampler::positionIsConstant(*n.channel, translationTolerance));
            if (translates) {
                src.positionColumn = plan.columns;
                joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
                plan.columns += 3;
            }
            src.rotationColumn = plan.columns;
            for (Channel c : {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation})
                joint.channels.push_back(c);
            plan.columns += 3;
            if (!n.channel && plan.restPoseJoints.size() < 1000)
                plan.restPoseJoints << joint.name;
        }
        jointOfNode[static_cast<size_t>(i)] = static_cast<int>(plan.joints.size());
        plan.joints.push_back(std::move(joint));
        plan.sources.push_back(src);
    }
    return true;
}

/** Frame rate and sample times from the keys; false (with error.message) when unusable. */
bool planFrames(const aiAnimation &animation, const JointPlan &plan, const AssimpConversion &conversion,
                const ReadLimits &limits, const QString &fileName, FrameGrid &grid, LoadError &error)
{
    double last = 0;
    bool anyKey = false;
    qint64 mostKeys = 0;
    auto span = [&](double a, double b) {
        grid.first = anyKey ? std::min(grid.first, a) : a;
        last = anyKey ? std::max(last, b) : b;
        anyKey = true;
    };
    for (const JointSource &s : plan.sources) {
        if (!s.channel)
            continue;
        mostKeys = std::max<qint64>(mostKeys, std::max(s.channel->mNumPositionKeys, s.channel->mNumRotationKeys));
        if (s.channel->mNumPositionKeys)
            span(s.channel->mPositionKeys[0].mTime, s.channel->mPositionKeys[s.channel->mNumPositionKeys - 1].mTime);
        if (s.channel->mNumRotationKeys)
            span(s.channel->mRotationKeys[0].mTime, s.channel->mRotationKeys[s.channel->mNumRotationKeys - 1].mTime);
    }
    grid.ticksPerSecond = animation.mTicksPerSecond > 0 && std::isfinite(animation.mTicksPerSecond)
        ? animation.mTicksPerSecond : 25.0; // Assimp's own default when a file does not say
    const double interval = smallestKeyInterval(plan.sources);
    if (conversion.ticksAreFrames) {
        grid.fps = snapFrameRate(grid.ticksPerSecond);
        grid.step = 1.0;
        // Keys baked more often than the declared time mode (120 Hz keys in a 24 fps file)
        // would be skipped by sampling once per frame: follow the keys then.
        if (interval > 0 && interval < 0.95) {
            grid.fps = snapFrameRate(grid.ticksPerSecond / interval);
            grid.step = grid.ticksPerSecond / grid.fps;
            grid.denserThanTimeMode = true;
        }
    } else {
        grid.fps = interval > 0 ? snapFrameRate(grid.ticksPerSecond / interval) : 30.0;
        grid.step = grid.ticksPerSecond / grid.fps;
    }
    if (!(grid.fps >= 1.0 && grid.fps <= 10000.0) || !(grid.step > 0)) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 has an unusable frame rate (%2 frames per second)")
                            .arg(fileName).arg(grid.fps);
        return false;
    }
    const double spanFrames = anyKey ? (last - grid.first) / grid.step : 0.0;
    const double channels = std::max(plan.columns, 1);
    if (!(spanFrames >= 0) || spanFrames + 1 > double(limits.maxFrames) || (spanFrames + 1) * channels > double(limits.maxValues)) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 is too long (%2 s at %3 frames per second)")
                            .arg(fileName).arg((last - grid.first) / grid.ticksPerSecond).arg(grid.fps);
        return false;
    }
    // A few keys hours apart would be sampled into millions of frames (a 4-KB file asked for 10
    // million): a take has at most kMaxFramesPerKey frames per key of its densest channel, or
    // kFramesAlwaysAllowed (a hand-keyed clip of sparse keys stays readable).
    constexpr double kMaxFramesPerKey = 100.0;
    constexpr double kFramesAlwaysAllowed = 100000.0;
    if (spanFrames + 1 > std::max(kFramesAlwaysAllowed, kMaxFramesPerKey * double(mostKeys))) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 would be %2 frames sampled from only %3 keys per channel")
                            .arg(fileName).arg(std::llround(spanFrames) + 1).arg(mostKeys);
        return false;
    }
    grid.frames = static_cast<int>(std::llround(spanFrames)) + 1;
    // Regular keys whose interval is a little off the snapped rate (a BVH's "0.008333") are
    // still sampled exactly at the keys: spread the frames over the keyed span.
    if ((!conversion.ticksAreFrames || grid.denserThanTimeMode) && grid.frames > 1)
        grid.step = (last - grid.first) / (grid.frames - 1);
    return true;
}

/** Every joint at every frame of the grid, as BVH channel values. */
std::vector<float> sampleMotion(const JointPlan &plan, const FrameGrid &grid, const AssimpConversion &conversion)
{
    const double unit = conversion.metersPerUnit > 0 && std::isfinite(conversion.metersPerUnit) ? conversion.metersPerUnit : 1.0;
    const Eigen::Matrix3d &axes = conversion.toYUp;
    const Eigen::Matrix3d axesT = axes.transpose();
    std::vector<AssimpKeySampler> samplers;
    samplers.reserve(plan.sources.size());
    for (const JointSource &s : plan.sources)
        samplers.emplace_back(s.channel, s.rest.position, s.rest.rotation);
    std::vector<EulerZxyTracker> trackers(plan.sources.size());
    std::vector<float> data(static_cast<size_t>(grid.frames) * static_cast<size_t>(plan.columns), 0.0f);
    float *row = data.data();
    for (int f = 0; f < grid.frames; ++f, row += plan.columns) {
        const double ticks = grid.first + f * grid.step;
        for (size_t j = 0; j < plan.sources.size(); ++j) {
            const JointSource &s = plan.sources[j];
            if (s.rotationColumn < 0)
                continue;
            if (s.positionColumn >= 0) {
                const Eigen::Vector3d p = unit * (axes * (s.parentPosition + s.parentScale * (s.parentWorldRest * samplers[j].position(ticks))));
                for (int a = 0; a < 3; ++a)
                    row[s.positionColumn + a] = static_cast<float>(p[a]);
            }
            const Eigen::Matrix3d local = s.parentWorldRest * samplers[j].rotation(ticks).toRotationMatrix() * s.worldRest.transpose();
            const Eigen::Vector3d e = trackers[j].next(axes * local * axesT);
            for (int a = 0; a < 3; ++a)
                row[s.rotationColumn + a] = static_cast<float>(e[a] * kRadToDeg);
        }
    }
    return data;
}

} // namespace

bool AssimpSceneConverter::convert(const aiScene &scene, const QString &path, const AssimpConversion &conversion,
                                   const ReadLimits &limits, Take &out, LoadError &error)
{
    error = LoadError();
    error.file = path;
    const QString fileName = QFileInfo(path).fileName();
    if (scene.mNumAnimations == 0 || !scene.mAnimations || !scene.mRootNode) {
        error.message = QCoreApplication::translate("AssimpReader", "no animation in %1").arg(fileName);
        return false;
    }
    if (conversion.animationIndex < 0 || conversion.animationIndex >= static_cast<int>(scene.mNumAnimations)
        || !scene.mAnimations[conversion.animationIndex]) {
        error.message = QCoreApplication::translate("AssimpReader", "%1 has no animation number %2 (it holds %3)")
                            .arg(fileName).arg(conversion.animationIndex + 1).arg(scene.mNumAnimations);
        return false;
    }
    const aiAnimation &animation = *scene.mAnimations[conversion.animationIndex];
    AssimpSkeletonPicker picker;
    if (!picker.pick(scene, animation, fileName, limits.maxDepth, error))
        return false;
    JointPlan plan;
    if (!planJoints(picker, conversion, limits.maxJoints, plan)) {
        error.message = QCoreApplication::translate("AssimpReader", "the skeleton of %1 has more than %2 joints").arg(fileName).arg(limits.maxJoints);
        return false;
    }
    FrameGrid grid;
    if (!planFrames(animation, plan, conversion, limits, fileName, grid, error))
        return false;

    Take take;
    take.motion.assign(sampleMotion(plan, grid, conversion), grid.frames, plan.columns, 1.0 / grid.fps);
    take.skeleton = Skeleton(std::move(plan.joints));
    take.sourcePath = QFileInfo(path).absoluteFilePath();
    take.formatName = conversion.formatName;
    take.upAxis = UpAxis::Y;
    if (!plan.restPoseJoints.isEmpty()) {
        const int count = static_cast<int>(plan.restPoseJoints.size());
        const QString names = plan.restPoseJoints.mid(0, 12).join(QLatin1String(", "));
        take.warnings << QCoreApplication::translate("AssimpReader", "%n joint(s) have no keys in the animation and keep their rest pose: %1",
                                                     nullptr, count).arg(names);
    }
    if (grid.denserThanTimeMode)
        take.warnings << QCoreApplication::translate("AssimpReader", "%1 declares %2 frames per second but has keys at %3 per second; the take follows the keys")
                             .arg(fileName).arg(snapFrameRate(grid.ticksPerSecond)).arg(grid.fps);
    if (plan.nonUniformScale)
        take.warnings << QCoreApplication::translate("AssimpReader", "non-uniform node scale in %1 is read as its average").arg(fileName);
    out = std::move(take);
    return true;
}

} // namespace mocapcut
