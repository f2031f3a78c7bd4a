// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "animationclip.h"
#include "model/motion.h"
#include "model/skeleton.h"

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringList>

namespace mocapcut {

/** One animation of an exported glTF file: frames [first, last] of the take, under a name. */
using GltfClip = AnimationClip;

/**
 * Writes a take's skeleton and clips as binary glTF 2.0 (.glb) for game engines
 * and the web: one node per joint (End Sites included, so importers see where the
 * last bones end) placed at its offset with the identity rest rotation as in BVH,
 * a skin listing them (so Blender builds an armature; no mesh is needed), and one
 * animation per clip sampled at every frame — a rotation track per joint (its
 * channels composed in file order, as forward kinematics does) and a translation
 * track per joint with position channels. Times start at 0 in each animation.
 * Lengths are written as they are in the take (glTF means metres).
 */
class GltfWriter {
public:
    /**
     * The animation names toGlb() writes: each clip's name ("clip N" when empty), with
     * "_2", "_3"... on repeats, since engines list and pick animations by name.
     */
    static QStringList animationNames(const QList<GltfClip> &clips);
    static QByteArray toGlb(const Skeleton &skeleton, const Motion &motion, const QList<GltfClip> &clips);
    /** Atomic write (QSaveFile); on failure returns false and sets error (translated). */
    static bool writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion,
                          const QList<GltfClip> &clips, QString *error = nullptr);
};

} // namespace mocapcut
