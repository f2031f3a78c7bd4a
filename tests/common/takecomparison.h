// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the writer tests (glTF, FBX, Blender's FBX import): an exported clip read back is
// compared with the source take joint by joint and bone angle by bone angle.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "model/cutlist.h"
#include "model/take.h"

#include <QString>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapcut::testing {

/** The joint positions of take at frame (forward kinematics). */
inline std::vector<Eigen::Vector3d> pose(const Take &take, int frame)
{
    std::vector<Eigen::Vector3d> p(static_cast<size_t>(take.skeleton.jointCount()));
    ForwardKinematics(take.skeleton).pose(take.motion.row(frame), p.data());
    return p;
}

/** How far a clip read back is from its source. */
struct TakeDifference {
    double distance = 0;         ///< largest joint distance, in take units
    double angle = 0;            ///< largest bone-angle difference, degrees
    bool anglesCompared = false; ///< false when the source has no limbs to compare (a toy skeleton)
    QString missingJoint;        ///< a source joint the clip lacks (then nothing else was compared)
};

/**
 * A root that never moves and carries one branch: the FBX reader folds such a node (a
 * Collada "Scene" node, Blender's armature object) into the placement of the skeleton.
 */
inline bool isStaticWrapper(const Take &take, int joint)
{
    const Joint &j = take.skeleton.joint(joint);
    if (j.parent >= 0 || take.skeleton.children(joint).size() != 1)
        return false;
    for (size_t c = 0; c < j.channels.size(); ++c)
        for (int f = 1; f < take.motion.frameCount(); ++f)
            if (take.motion.value(f, j.firstChannel + int(c)) != take.motion.value(0, j.firstChannel + int(c)))
                return false;
    return true;
}

/**
 * Compares back (a re-imported clip) with frames [first, first + frames of back) of source,
 * joint by name; a static wrapper root of the source may be missing from back.
 */
inline TakeDifference compareTakes(const Take &source, int first, const Take &back)
{
    TakeDifference d;
    std::vector<int> match(static_cast<size_t>(source.skeleton.jointCount()));
    for (int j = 0; j < source.skeleton.jointCount(); ++j) {
        match[static_cast<size_t>(j)] = back.skeleton.indexOf(source.skeleton.joint(j).name);
        if (match[static_cast<size_t>(j)] < 0 && !isStaticWrapper(source, j)) {
            d.missingJoint = source.skeleton.joint(j).name;
            return d;
        }
    }
    for (int f = 0; f < back.motion.frameCount(); ++f) {
        const std::vector<Eigen::Vector3d> want = pose(source, first + f);
        const std::vector<Eigen::Vector3d> got = pose(back, f);
        for (int j = 0; j < source.skeleton.jointCount(); ++j)
            if (match[static_cast<size_t>(j)] >= 0)
                d.distance = std::max(d.distance, (got[static_cast<size_t>(match[static_cast<size_t>(j)])] - want[static_cast<size_t>(j)]).norm());
    }
    FeatureSignal a, b;
    if (!computeFeatures(source, detectBoneMap(source.skeleton).map, a))
        return d; // no limbs found (a toy skeleton): the joint positions say it all
    if (!computeFeatures(back, detectBoneMap(back.skeleton).map, b)) {
        d.angle = 1e300;
        return d;
    }
    d.anglesCompared = true;
    for (int f = 0; f < back.motion.frameCount(); ++f)
        for (int k = 0; k < kLimbBoneCount; ++k)
            d.angle = std::max(d.angle, std::abs(double(a.angle(first + f, k)) - b.angle(f, k)) * 180.0 / M_PI);
    return d;
}

/** Confirmed cuts at frames 240 and 480 of a take of frames, the three clips labelled labels[0..2]. */
inline CutList threeClips(int frames, const QStringList &labels)
{
    CutList cuts(frames);
    for (int f : {240, 480}) {
        Cut c;
        c.frame = f;
        cuts.insert(c);
    }
    for (int i = 0; i < 3; ++i)
        cuts.setClipLabel(i, labels.value(i));
    return cuts;
}

} // namespace mocapcut::testing
