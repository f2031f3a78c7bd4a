// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/take.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace mocapcut {

/** Hard limits every reader enforces before allocating (docs/FORMATS.md lists them). */
struct ReadLimits {
    qint64 maxFileBytes = qint64(4) * 1024 * 1024 * 1024; ///< 4 GiB
    int maxJoints = 1024;
    int maxDepth = 256;
    qint64 maxFrames = 50'000'000;
    qint64 maxValues = qint64(1) << 31; ///< frames * channels
    /** No line of BVH/ASF/AMC text is longer (a 1024-joint BVH row is ~80 KB); bounds every scan. */
    qint64 maxLineBytes = qint64(1) << 20;
    /** BVH text before the first motion row (HIERARCHY + MOTION header; real ones are < 1 MB). */
    qint64 maxHeaderBytes = qint64(16) << 20;
    int maxThreads = 0; ///< threads a reader may use for one large file; 0 = one per core
};

/** Reads BVH text into a Take. Never throws; on failure returns false and fills error. */
class BvhReader {
public:
    /**
     * With sha256Hex, also the hex SHA-256 of the bytes parsed (= the file's), computed on
     * a second thread while the text is parsed; left empty when the read fails.
     */
    static bool readFile(const QString &path, Take &out, LoadError &error,
                         const ProgressCallback &progress = {}, const ReadLimits &limits = {},
                         QByteArray *sha256Hex = nullptr);
    /** displayName is what error messages call the file. */
    static bool readData(const QByteArray &data, const QString &displayName, Take &out,
                         LoadError &error, const ProgressCallback &progress = {},
                         const ReadLimits &limits = {});
};

/**
 * Reads CMU ASF/AMC. path may be the .amc (the .asf is looked for beside it: same
 * stem prefix before '_', e.g. 02_01.amc -> 02.asf, or the only .asf in the folder)
 * or asfPath can be given explicitly. The skeleton is converted to BVH conventions
 * (joint offsets from direction*length, channels in the ASF dof/axis order) so the
 * rest of MocapCut treats both formats alike.
 */
class AsfAmcReader {
public:
    static bool readFile(const QString &amcPath, const QString &asfPath, Take &out,
                         LoadError &error, const ProgressCallback &progress = {},
                         const ReadLimits &limits = {});
};

/**
 * Picks the reader from the file extension (the TakeFormat registry, takeformat.h: .bvh, .amc;
 * .fbx, .gltf, .glb, .dae through AssimpReader, in its helper process when one is set). animation picks one of the file's
 * animations (see takeAnimations; BVH and ASF/AMC have only animation 0). With sha256Hex, also
 * the hex SHA-256 of the file (of the .amc for ASF/AMC), as sha256OfFile() would give it.
 */
bool readTake(const QString &path, Take &out, LoadError &error,
              const ProgressCallback &progress = {}, const ReadLimits &limits = {},
              QByteArray *sha256Hex = nullptr, int animation = 0);

/**
 * The names of the animations in path, one take each, in file order: one (empty) name for BVH
 * and ASF/AMC; for FBX, glTF and Collada the names the file gives them (possibly empty or
 * repeated). False with error filled when the file cannot be read or holds no animation.
 */
bool takeAnimations(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits = {});

/** The display name of animation index of a file with names (all of them): the file's base name, plus the animation's name when there are several. */
QString takeDisplayName(const QString &path, const QStringList &names, int index);

} // namespace mocapcut
