// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: Assimp's parse of arbitrary bytes, then AssimpSceneConverter on whatever
// scene Assimp accepts. The first byte picks the format Assimp is told to expect
// ('0' FBX, '1' GLB, '2' glTF, '3' Collada, other bytes modulo 4); the rest is the file.
// Build and run: see tests/fuzz/README.md.
#include "fuzz_common.h"

#include "io/assimpreader.h"
#include "io/assimpsceneconverter.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <QString>
#include <cmath>

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    if (size < 2)
        return 0;
    static const char *hints[] = {"fbx", "glb", "gltf", "dae"};
    const char *hint = hints[data[0] % 4];
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFileFromMemory(data + 1, size - 1, 0, hint);
    if (!scene)
        return 0;
    ReadLimits limits;
    AssimpConversion conversion = AssimpReader::conversionFor(*scene, QString::fromLatin1(hint));
    for (unsigned a = 0; a < std::max(1u, std::min(scene->mNumAnimations, 4u)); ++a) {
        conversion.animationIndex = int(a);
        Take take;
        LoadError error;
        const bool ok = AssimpSceneConverter::convert(*scene, QStringLiteral("fuzz.") + QLatin1String(hint), conversion,
                                                      limits, take, error);
        // The contract: success means a consistent take, failure means a message.
        if (ok) {
            if (take.motion.channelCount() != take.skeleton.channelCount() || take.motion.frameCount() < 1)
                __builtin_trap();
            if (!(take.motion.frameTime() > 0.0) || !std::isfinite(take.motion.frameTime()))
                __builtin_trap();
            for (const float v : take.motion.data())
                if (!std::isfinite(v))
                    __builtin_trap();
        } else if (error.message.isEmpty()) {
            __builtin_trap();
        }
    }
    return 0;
}
