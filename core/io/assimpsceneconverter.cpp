#include "assimpsceneconverter.h"

#include "assimpkeysampler.h"
#include "eulerzxy.h"

#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QSet>
#include <cmath>
#include <vector>

namespace mocapcut {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
/** Scenes are walked before anything is bounded by the skeleton; a real one has a few thousand nodes. */
constexpr int kMaxSceneNodes = 1'000'000;

/** A scene node in pre-order, so parents come first and a subtree is [index, end). */
struct SceneNode {
    const aiNode *node = nullptr;
    int parent = -1;
    int end = 0;
    const aiNodeAnim *channel = nullptr;
    bool wanted = false;    ///< animated, or a bone of a skinned mesh
    bool hasWanted = false; ///< itself or a descendant is wanted
};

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

bool flattenScene(const aiNode *root, int maxDepth, std::vector<SceneNode> &nodes)
{
    struct Item { const aiNode *node; int parent; int depth; };
    std::vector<Item> stack{{root, -1, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (!item.node)
            continue;
        if (item.depth > maxDepth || static_cast<int>(nodes.size()) >= kMaxSceneNodes)
            return false;
        SceneNode n;
        n.node = item.node;
        n.parent = item.parent;
        nodes.push_back(n);
        const int self = static_cast<int>(nodes.size()) - 1;
        if (item.node->mChildren)
            for (unsigned c = item.node->mNumChildren; c-- > 0;)
                stack.push_back({item.node->mChildren[c], self, item.depth + 1});
    }
    // Pre-order: a node's subtree ends where the next node not below it starts.
    for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) {
        SceneNode &n = nodes[static_cast<size_t>(i)];
        if (n.end == 0)
            n.end = i + 1;
        if (n.parent >= 0) {
            SceneNode &p = nodes[static_cast<size_t>(n.parent)];
            p.end = std::max(p.end, n.end);
        }
    }
    return true;
}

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

    std::vector<SceneNode> nodes;
    if (!flattenScene(scene.mRootNode, limits.maxDepth, nodes)) {
        error.message = QCoreApplication::translate("AssimpReader", "the node hierarchy of %1 is deeper than %2 levels or has more than %3 nodes")
                            .arg(fileName).arg(limits.maxDepth).arg(kMaxSceneNodes);
        return false;
    }
    QHash<QByteArray, int> byName;
    for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) // the first node of a name wins
        byName.insert(QByteArray(nodes[static_cast<size_t>(i)].node->mName.C_Str()), i);

    bool badKeys = false;
    for (unsigned c = 0; animation.mChannels && c < animation.mNumChannels; ++c) {
        const aiNodeAnim *ch = animation.mChannels[c];
        if (!ch)
            continue;
        const auto it = byName.constFind(QByteArray(ch->mNodeName.C_Str()));
        if (it == byName.constEnd())
            continue;
        if (!AssimpKeySampler::checkKeys(*ch)) {
            badKeys = true;
            continue;
        }
        SceneNode &n = nodes[static_cast<size_t>(*it)];
        if (!n.channel && (ch->mNumPositionKeys > 0 || ch->mNumRotationKeys > 0)) {
            n.channel = ch;
            n.wanted = true;
        }
    }
    if (badKeys) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 has keys that are not numbers or go back in time").arg(fileName);
        return false;
    }
    int animated = 0;
    for (const SceneNode &n : nodes)
        animated += n.wanted ? 1 : 0;
    if (animated == 0) {
        error.message = QCoreApplication::translate("AssimpReader", "no animation in %1: its animation '%2' moves none of its nodes")
                            .arg(fileName, QString::fromUtf8(animation.mName.C_Str()));
        return false;
    }
    // Skinned meshes: their bones belong to the skeleton even when this animation leaves them alone.
    for (unsigned m = 0; scene.mMeshes && m < scene.mNumMeshes; ++m) {
        const aiMesh *mesh = scene.mMeshes[m];
        for (unsigned b = 0; mesh && mesh->mBones && b < mesh->mNumBones; ++b) {
            if (!mesh->mBones[b])
                continue;
            const auto it = byName.constFind(QByteArray(mesh->mBones[b]->mName.C_Str()));
            if (it != byName.constEnd())
                nodes[static_cast<size_t>(*it)].wanted = true;
        }
    }
    for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) {
        SceneNode &n = nodes[static_cast<size_t>(i)];
        n.hasWanted = n.hasWanted || n.wanted;
        if (n.hasWanted && n.parent >= 0)
            nodes[static_cast<size_t>(n.parent)].hasWanted = true;
    }

    // Lowest common ancestor of the wanted nodes.
    int root = -1;
    for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
        if (!nodes[static_cast<size_t>(i)].wanted)
            continue;
        if (root < 0)
            root = i;
        while (!(root <= i && i < nodes[static_cast<size_t>(root)].end))
            root = nodes[static_cast<size_t>(root)].parent;
    }
    // Fold static roots with one branch (armature objects) into the placement of the skeleton.
    for (;;) {
        const SceneNode &r = nodes[static_cast<size_t>(root)];
        if (r.channel && !AssimpKeySampler::isConstant(*r.channel, 1e-5 * (1.0 + decompose(r.node->mTransformation).position.norm())))
            break;
        int branch = -1, branches = 0;
        for (int c = root + 1; c < r.end; c = nodes[static_cast<size_t>(c)].end)
            if (nodes[static_cast<size_t>(c)].hasWanted) {
                branch = c;
                ++branches;
            }
        if (branches != 1)
            break;
        root = branch;
    }

    // Where the skeleton's parent puts it, with folded nodes at their (constant) keyed pose.
    auto localMatrix = [](const SceneNode &n) {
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
    for (int a = nodes[static_cast<size_t>(root)].parent; a >= 0; a = nodes[static_cast<size_t>(a)].parent)
        parentWorld = localMatrix(nodes[static_cast<size_t>(a)]) * parentWorld;
    const Placement placement = decompose(parentWorld);
    bool nonUniformScale = placement.nonUniform;

    // Baked exports (Blender's FBX) key every bone's translation with float noise; only a
    // change above 1e-5 of the skeleton's size is a translating joint worth position channels.
    double skeletonSize = 0;
    for (int i = root; i < nodes[static_cast<size_t>(root)].end; ++i)
        if (nodes[static_cast<size_t>(i)].hasWanted)
            skeletonSize = std::max(skeletonSize, decompose(nodes[static_cast<size_t>(i)].node->mTransformation).position.norm());
    const double translationTolerance = 1e-5 * (skeletonSize > 0 ? skeletonSize : 1.0);

    // Joints: the subtree's nodes that lead to wanted ones, plus End Sites.
    const double unit = conversion.metersPerUnit > 0 && std::isfinite(conversion.metersPerUnit) ? conversion.metersPerUnit : 1.0;
    const Eigen::Matrix3d &axes = conversion.toYUp;
    std::vector<Joint> joints;
    std::vector<JointSource> sources;
    std::vector<int> jointOfNode(nodes.size(), -1);
    QStringList restPoseJoints;
    QSet<QString> usedNames;
    int column = 0;
    for (int i = root; i < nodes[static_cast<size_t>(root)].end; ++i) {
        const SceneNode &n = nodes[static_cast<size_t>(i)];
        const int parentJoint = i == root ? -1 : jointOfNode[static_cast<size_t>(n.parent)];
        if (i != root && parentJoint < 0)
            continue;
        const bool endSite = !n.hasWanted && n.node->mNumChildren == 0 && n.node->mNumMeshes == 0;
        if (!n.hasWanted && !endSite)
            continue;
        if (static_cast<int>(joints.size()) >= limits.maxJoints) {
            error.message = QCoreApplication::translate("AssimpReader", "the skeleton of %1 has more than %2 joints").arg(fileName).arg(limits.maxJoints);
            return false;
        }
        Joint joint;
        JointSource src;
        src.sceneIndex = i;
        src.channel = n.channel;
        src.rest = decompose(n.node->mTransformation);
        nonUniformScale = nonUniformScale || src.rest.nonUniform;
        if (parentJoint < 0) {
            src.parentWorldRest = placement.rotation.toRotationMatrix();
            src.parentPosition = placement.position;
            src.parentScale = placement.scale;
        } else {
            const JointSource &p = sources[static_cast<size_t>(parentJoint)];
            src.parentWorldRest = p.worldRest;
            src.parentScale = p.parentScale * p.rest.scale;
        }
        src.worldRest = src.parentWorldRest * src.rest.rotation.toRotationMatrix();

        QString name = nodeName(n.node);
        if (name.isEmpty())
            name = QStringLiteral("joint%1").arg(joints.size());
        for (int k = 2; usedNames.contains(name); ++k)
            name = nodeName(n.node) + QStringLiteral("_%1").arg(k);
        usedNames.insert(name);
        joint.name = name;
        joint.parent = parentJoint;
        joint.isEndSite = endSite;
        joint.endSiteNamed = endSite;
        Eigen::Vector3d t = src.rest.position;
        if (n.channel && n.channel->mNumPositionKeys)
            t = Eigen::Vector3d(n.channel->mPositionKeys[0].mValue.x, n.channel->mPositionKeys[0].mValue.y,
                                n.channel->mPositionKeys[0].mValue.z);
        const Eigen::Vector3d offset = src.parentPosition + src.parentScale * (src.parentWorldRest * t);
        joint.offset = unit * (axes * offset);
        joint.firstChannel = column;
        if (!endSite) {
            const bool translates = parentJoint < 0
                || (n.channel && !AssimpKeySampler::positionIsConstant(*n.channel, translationTolerance));
            if (translates) {
                src.positionColumn = column;
                joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
                column += 3;
            }
            src.rotationColumn = column;
            for (Channel c : {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation})
                joint.channels.push_back(c);
            column += 3;
            if (!n.channel && restPoseJoints.size() < 1000)
                restPoseJoints << name;
        }
        jointOfNode[static_cast<size_t>(i)] = static_cast<int>(joints.size());
        joints.push_back(std::move(joint));
        sources.push_back(src);
    }

    // Frame timing.
    double first = 0, last = 0;
    bool anyKey = false;
    for (const JointSource &s : sources) {
        if (!s.channel)
            continue;
        auto span = [&](double a, double b) {
            first = anyKey ? std::min(first, a) : a;
            last = anyKey ? std::max(last, b) : b;
            anyKey = true;
        };
        if (s.channel->mNumPositionKeys)
            span(s.channel->mPositionKeys[0].mTime, s.channel->mPositionKeys[s.channel->mNumPositionKeys - 1].mTime);
        if (s.channel->mNumRotationKeys)
            span(s.channel->mRotationKeys[0].mTime, s.channel->mRotationKeys[s.channel->mNumRotationKeys - 1].mTime);
    }
    const double ticksPerSecond = animation.mTicksPerSecond > 0 && std::isfinite(animation.mTicksPerSecond)
        ? animation.mTicksPerSecond : 25.0; // Assimp's own default when a file does not say
    double fps = 0, step = 0;
    bool denserThanTimeMode = false;
    if (conversion.ticksAreFrames) {
        fps = snapFrameRate(ticksPerSecond);
        step = 1.0;
        // Keys baked more often than the declared time mode (120 Hz keys in a 24 fps file)
        // would be skipped by sampling once per frame: follow the keys then.
        const double interval = smallestKeyInterval(sources);
        if (interval > 0 && interval < 0.95) {
            fps = snapFrameRate(ticksPerSecond / interval);
            step = ticksPerSecond / fps;
            denserThanTimeMode = true;
        }
    } else {
        const double interval = smallestKeyInterval(sources);
        fps = interval > 0 ? snapFrameRate(ticksPerSecond / interval) : 30.0;
        step = ticksPerSecond / fps;
    }
    if (!(fps >= 1.0 && fps <= 10000.0) || !(step > 0)) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 has an unusable frame rate (%2 frames per second)").arg(fileName).arg(fps);
        return false;
    }
    const double spanFrames = anyKey ? (last - first) / step : 0.0;
    const qint64 channels = std::max(column, 1);
    if (!(spanFrames >= 0) || spanFrames + 1 > double(limits.maxFrames) || (spanFrames + 1) * double(channels) > double(limits.maxValues)) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 is too long (%2 s at %3 frames per second)")
                            .arg(fileName).arg((last - first) / ticksPerSecond).arg(fps);
        return false;
    }
    const int frames = static_cast<int>(std::llround(spanFrames)) + 1;
    // Regular keys whose interval is a little off the snapped rate (a BVH's "0.008333") are
    // still sampled exactly at the keys: spread the frames over the keyed span.
    if ((!conversion.ticksAreFrames || denserThanTimeMode) && frames > 1)
        step = (last - first) / (frames - 1);

    // Sample every frame.
    std::vector<AssimpKeySampler> samplers;
    std::vector<EulerZxyTracker> trackers(sources.size());
    samplers.reserve(sources.size());
    for (const JointSource &s : sources)
        samplers.emplace_back(s.channel, s.rest.position, s.rest.rotation);
    std::vector<float> data(static_cast<size_t>(frames) * static_cast<size_t>(column), 0.0f);
    const Eigen::Matrix3d axesT = axes.transpose();
    for (int f = 0; f < frames; ++f) {
        const double ticks = first + f * step;
        float *row = data.data() + static_cast<size_t>(f) * static_cast<size_t>(column);
        for (size_t j = 0; j < sources.size(); ++j) {
            const JointSource &s = sources[j];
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

    Take take;
    take.skeleton = Skeleton(std::move(joints));
    take.motion.assign(std::move(data), frames, column, 1.0 / fps);
    take.sourcePath = QFileInfo(path).absoluteFilePath();
    take.formatName = conversion.formatName;
    take.upAxis = UpAxis::Y;
    if (!restPoseJoints.isEmpty()) {
        const int count = static_cast<int>(restPoseJoints.size());
        const QString names = restPoseJoints.mid(0, 12).join(QLatin1String(", "));
        take.warnings << QCoreApplication::translate("AssimpReader", "%n joint(s) have no keys in the animation and keep their rest pose: %1",
                                                     nullptr, count).arg(names);
    }
    if (denserThanTimeMode)
        take.warnings << QCoreApplication::translate("AssimpReader", "%1 declares %2 frames per second but has keys at %3 per second; the take follows the keys")
                             .arg(fileName).arg(snapFrameRate(ticksPerSecond)).arg(fps);
    if (nonUniformScale)
        take.warnings << QCoreApplication::translate("AssimpReader", "non-uniform node scale in %1 is read as its average").arg(fileName);
    out = std::move(take);
    return true;
}

} // namespace mocapcut
