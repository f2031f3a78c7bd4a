// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"

#include <QString>
#include <vector>

struct aiAnimation;
struct aiNode;
struct aiNodeAnim;
struct aiScene;

namespace mocapcut {

/**
 * Decides which nodes of an Assimp scene form the skeleton of one animation: the smallest
 * subtree holding every animated node and every bone of a skinned mesh, after folding
 * static roots with a single branch that are not bones (Blender's armature object,
 * Assimp's RootNode) into the placement of the skeleton. Walks the scene without recursion
 * and bounds it.
 */
class AssimpSkeletonPicker {
public:
    /** A scene node in pre-order, so parents come first and a subtree is [index, end). */
    struct Node {
        const aiNode *node = nullptr;
        int parent = -1;
        int end = 0;
        const aiNodeAnim *channel = nullptr; ///< this animation's keys for the node, if any
        bool bone = false;                   ///< a bone of a skinned mesh
        bool wanted = false;                 ///< animated, or a bone
        bool hasWanted = false;              ///< itself or a descendant is wanted
    };

    /** Fills nodes and root; on failure error.message says why (error.file is left to the caller). */
    bool pick(const aiScene &scene, const aiAnimation &animation, const QString &fileName, int maxDepth,
              LoadError &error);

    const std::vector<Node> &nodes() const { return mNodes; }
    const Node &node(int i) const { return mNodes[static_cast<size_t>(i)]; }
    /** Index of the skeleton's root in nodes(). */
    int root() const { return mRoot; }

private:
    bool flatten(const aiNode *root, int maxDepth);
    bool attachChannels(const aiAnimation &animation);
    void markBones(const aiScene &scene);
    void findRoot();

    std::vector<Node> mNodes;
    int mRoot = -1;
};

} // namespace mocapcut
