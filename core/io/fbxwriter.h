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

/**
 * Writes a take's skeleton and clips as binary FBX 7.4 for MotionBuilder, Maya, Unity,
 * Unreal and Blender: one LimbNode model per joint (End Sites included, so importers see
 * where the last bones end) with a skeleton node attribute, placed at its offset with the
 * identity rest rotation as in BVH, and no mesh, skin or blend shape. Each clip is an
 * animation stack (with one layer of the same name) at the take's frame rate: per joint an
 * "R" curve node (its channels composed in file order, as forward kinematics does, written
 * as FBX's default XYZ Euler angles kept continuous), per joint with position channels a
 * "T" curve node, linear keys starting at time 0 in each stack. Keys are reduced: each curve
 * keeps only the frames that importers, interpolating linearly (the angles, or slerped, or
 * the quaternions) at the union of the node's key times, do not rebuild within 0.002°
 * without, the first and last always (see curvekeyreduction.h), with angles rounded to
 * 1/512°. A curve that stays at 0, the joint's rest value, in every clip is left out. Models
 * list only what differs from the Model template in the file's definitions (their
 * translation).
 *
 * The file declares Y up, Z front, X right (right-handed), the frame rate (one of FBX's
 * time modes, else a custom rate) and a unit of one metre (UnitScaleFactor 100): lengths
 * are written as they are in the take, as the glTF export does.
 */
class FbxWriter {
public:
    /**
     * The animation stack names toFbx() writes: each clip's name ("clip_N" when empty),
     * with "_2", "_3"... on repeats, since engines list and pick takes by name.
     */
    static QStringList animationNames(const QList<AnimationClip> &clips);
    /** The file's bytes; empty (with *error, translated) when the clips do not fit in the motion. */
    static QByteArray toFbx(const Skeleton &skeleton, const Motion &motion, const QList<AnimationClip> &clips,
                            QString *error = nullptr);
    /** Atomic write (QSaveFile); on failure returns false and sets error (translated). */
    static bool writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion,
                          const QList<AnimationClip> &clips, QString *error = nullptr);
};

} // namespace mocapcut
