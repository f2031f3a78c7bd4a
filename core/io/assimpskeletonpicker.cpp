// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimpskeletonpicker.h"

#include "assimpkeysampler.h"

#include <assimp/scene.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QHash>

namespace mocapcut {

namespace {

/** Scenes are walked before anything is bounded by the skeleton; a real one has a few thousand nodes. */
constexpr int kMaxSceneNodes = 1'000'000;

QHash<QByteArray, size_t> nodesByName(const std::vector<AssimpSkeletonPicker::Node> &nodes)
{
    QHash<QByteArray, size_t> byName;
    for (size_t i = nodes.size(); i-- > 0;) // the first node of a name wins
        byName.insert(QByteArray(nodes[i].node->mName.C_Str()), i);
    return byName;
}

} // namespace

bool AssimpSkeletonPicker::pick(const aiScene &scene, const aiAnimation &animation, const QString &fileName, int maxDepth,
                                LoadError &error)
{
    if (!flatten(scene.mRootNode, maxDepth)) {
        error.message = QCoreApplication::translate("AssimpReader", "the node hierarchy of %1 is deeper than %2 levels or has more than %3 nodes")
                            .arg(fileName).arg(maxDepth).arg(kMaxSceneNodes);
        return false;
    }
    if (!attachChannels(animation)) {
        error.message = QCoreApplication::translate("AssimpReader", "the animation in %1 has keys that are not numbers or go back in time").arg(fileName);
        return false;
    }
    bool animated = false;
    for (const Node &n : mNodes)
        animated = animated || n.wanted;
    if (!animated) {
        error.message = QCoreApplication::translate("AssimpReader", "no animation in %1: its animation '%2' moves none of its nodes")
                            .arg(fileName, QString::fromUtf8(animation.mName.C_Str()));
        return false;
    }
    markBones(scene);
    for (auto n = mNodes.rbegin(); n != mNodes.rend(); ++n) {
        n->hasWanted = n->hasWanted || n->wanted;
        if (n->hasWanted && n->parent >= 0)
            mNodes[static_cast<size_t>(n->parent)].hasWanted = true;
    }
    findRoot();
    return true;
}

bool AssimpSkeletonPicker::flatten(const aiNode *root, int maxDepth)
{
    mNodes.clear();
    struct Item { const aiNode *node; int parent; int depth; };
    std::vector<Item> stack{{root, -1, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (!item.node)
            continue;
        if (item.depth > maxDepth || static_cast<int>(mNodes.size()) >= kMaxSceneNodes)
            return false;
        Node n;
        n.node = item.node;
        n.parent = item.parent;
        mNodes.push_back(n);
        const int self = static_cast<int>(mNodes.size()) - 1;
        if (item.node->mChildren)
            for (unsigned c = item.node->mNumChildren; c-- > 0;)
                stack.push_back({item.node->mChildren[c], self, item.depth + 1});
    }
    // Pre-order: a node's subtree ends where the next node not below it starts.
    for (int i = static_cast<int>(mNodes.size()) - 1; i >= 0; --i) {
        Node &n = mNodes[static_cast<size_t>(i)];
        if (n.end == 0)
            n.end = i + 1;
        if (n.parent >= 0) {
            Node &p = mNodes[static_cast<size_t>(n.parent)];
            p.end = std::max(p.end, n.end);
        }
    }
    return !mNodes.empty();
}

bool AssimpSkeletonPicker::attachChannels(const aiAnimation &animation)
{
    const QHash<QByteArray, size_t> byName = nodesByName(mNodes);
    for (unsigned c = 0; animation.mChannels && c < animation.mNumChannels; ++c) {
        const aiNodeAnim *ch = animation.mChannels[c];
        if (!ch)
            continue;
        const auto it = byName.constFind(QByteArray(ch->mNodeName.C_Str()));
        if (it == byName.constEnd())
            continue;
        if (!AssimpKeySampler::checkKeys(*ch))
            return false;
        Node &n = mNodes[*it];
        if (!n.channel && (ch->mNumPositionKeys > 0 || ch->mNumRotationKeys > 0)) {
            n.channel = ch;
            n.wanted = true;
        }
    }
    return true;
}

void AssimpSkeletonPicker::markBones(const aiScene &scene)
{
    // Skinned meshes: their bones belong to the skeleton even when this animation leaves them alone.
    const QHash<QByteArray, size_t> byName = nodesByName(mNodes);
    for (unsigned m = 0; scene.mMeshes && m < scene.mNumMeshes; ++m) {
        const aiMesh *mesh = scene.mMeshes[m];
        for (unsigned b = 0; mesh && mesh->mBones && b < mesh->mNumBones; ++b) {
            if (!mesh->mBones[b])
                continue;
            const auto it = byName.constFind(QByteArray(mesh->mBones[b]->mName.C_Str()));
            if (it != byName.constEnd()) {
                mNodes[*it].wanted = true;
                mNodes[*it].bone = true;
            }
        }
    }
}

void AssimpSkeletonPicker::findRoot()
{
    // Lowest common ancestor of the wanted nodes.
    mRoot = -1;
    for (int i = 0; i < static_cast<int>(mNodes.size()); ++i) {
        if (!mNodes[static_cast<size_t>(i)].wanted)
            continue;
        if (mRoot < 0)
            mRoot = i;
        while (!(mRoot <= i && i < mNodes[static_cast<size_t>(mRoot)].end))
            mRoot = mNodes[static_cast<size_t>(mRoot)].parent;
    }
    // A static node with one branch that is no bone only places the skeleton (an armature
    // object, Assimp's RootNode): fold it into the placement of the joint below.
    for (;;) {
        const Node &r = mNodes[static_cast<size_t>(mRoot)];
        const aiMatrix4x4 &m = r.node->mTransformation;
        const double size = aiVector3D(m.a4, m.b4, m.c4).Length();
        if (r.bone || (r.channel && !AssimpKeySampler::isConstant(*r.channel, 1e-5 * (1.0 + size))))
            break;
        int branch = -1, branches = 0;
        for (int c = mRoot + 1; c < r.end; c = mNodes[static_cast<size_t>(c)].end)
            if (mNodes[static_cast<size_t>(c)].hasWanted) {
                branch = c;
                ++branches;
            }
        if (branches != 1)
            break;
        mRoot = branch;
    }
}

} // namespace mocapcut
