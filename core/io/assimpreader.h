// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "assimpsceneconverter.h"
#include "model/loaderror.h"
#include "model/take.h"
#include "takereader.h"

#include <QString>
#include <QStringList>

struct aiScene;

namespace mocapcut {

/** Which of a file's animations becomes the take. */
struct AssimpReadOptions {
    int animationIndex = 0;
};

/**
 * Reads FBX (binary and ASCII), glTF 2.0 (.gltf with its buffers, .glb) and
 * Collada (.dae) skeleton animations through Assimp into a BVH-style Take
 * (see AssimpSceneConverter for how nodes become joints). Positions come out in
 * metres and Y-up whatever the file declares, so a take reads the same whichever
 * of these formats or BVH it came in. Never throws.
 */
class AssimpReader {
public:
    static bool readFile(const QString &path, Take &out, LoadError &error,
                         const AssimpReadOptions &options = {}, const ProgressCallback &progress = {},
                         const ReadLimits &limits = {});
    /** Names of the animations in the file (one take each), in file order. */
    static bool animationNames(const QString &path, QStringList &names, LoadError &error,
                               const ReadLimits &limits = {});
    /**
     * What a file of this suffix declares about units, axes and time (FBX metadata;
     * glTF is metres and Y up; Assimp applies Collada's own), for AssimpSceneConverter.
     */
    static AssimpConversion conversionFor(const aiScene &scene, const QString &suffix);
};

} // namespace mocapcut
