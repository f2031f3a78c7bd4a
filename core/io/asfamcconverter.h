// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "asfskeleton.h"
#include "eulerzxy.h"
#include "model/skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace mocapcut {

/**
 * Turns an ASF skeleton into the BVH-style Skeleton of MocapCut and AMC frames
 * into Motion rows, so FK, features and BVH export treat ASF/AMC like BVH.
 *
 * One Joint per connected ASF bone, placed at the bone's start: its offset is the
 * parent bone's direction * length (the root's children start at the root) and a
 * leaf bone gets an End Site at its own direction * length. All offsets live in
 * the ASF global rest frame, so every joint has the identity rest orientation,
 * as in BVH.
 *
 * An ASF bone moves in its own `axis` frame C (angles applied in the `axis`
 * order): with M the AMC rotation (dofs applied in the order they are listed,
 * so `dof rx ry rz` means M = Rz·Ry·Rx), the bone's rotation relative to its
 * parent in global rest axes is L = C·M·C⁻¹; the world rotation of a bone is the
 * product of the L along its chain. L is baked per frame into Euler angles
 * Zrotation Xrotation Yrotation (BVH intrinsic, R = Rz·Rx·Ry), kept continuous
 * from frame to frame. Translation dofs (tx ty tz, in the axis frame) become
 * position channels offset + C·t. The root always gets six channels.
 */
class AsfAmcConverter {
public:
    explicit AsfAmcConverter(const AsfSkeleton &asf);

    const Skeleton &skeleton() const { return mSkeleton; }

    /**
     * Writes one Motion row from one AMC frame: values holds asf.valueCount
     * numbers in bone/dof order, angles in radians. Allocation-free.
     */
    void convert(const double *values, float *row);

private:
    struct BoneChannels {
        int bone = -1;
        int positionColumn = -1;   ///< first of X/Y/Z position channels, or -1
        int rotationColumn = -1;   ///< first of Z/X/Y rotation channels, or -1
        Eigen::Matrix3d axis = Eigen::Matrix3d::Identity();   ///< C
        Eigen::Vector3d restOffset = Eigen::Vector3d::Zero();
        EulerZxyTracker euler;                                ///< keeps the angles continuous over frames
    };

    const AsfSkeleton &mAsf;
    Skeleton mSkeleton;
    std::vector<BoneChannels> mChannels;
};

/** Rotation about axis 0/1/2 by radians. */
Eigen::Matrix3d asfAxisRotation(int axis, double radians);
/** The ASF `axis` frame C of a bone (angles applied in axisOrder). */
Eigen::Matrix3d asfBoneAxis(const AsfBone &bone);
/** Euler angles (a, b, c) with R = Rz(a)·Rx(b)·Ry(c), b in [-pi/2, pi/2]. */
Eigen::Vector3d asfEulerZxy(const Eigen::Matrix3d &r);

} // namespace mocapcut
