// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/motion.h"
#include "model/skeleton.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mocapcut {

/**
 * World positions of every joint (End Sites included) from a Motion row.
 * Each joint's rotation is composed in its own CHANNELS order (intrinsic, as
 * BVH means it: "Zrotation Xrotation Yrotation" is Rz * Rx * Ry); position
 * channels, on any joint including the root, replace the offset component they
 * name (Blender's importer does the same). Positions stay in the file's own axes
 * and units. Angles in the row are degrees.
 */
class ForwardKinematics {
public:
    explicit ForwardKinematics(const Skeleton &skeleton);
    /**
     * Only evaluates the joints in `needed` and their ancestors (the others are
     * left untouched in pose()'s output). Used by the feature extractor, which
     * needs ~15 of a skeleton's joints.
     */
    ForwardKinematics(const Skeleton &skeleton, const std::vector<int> &needed);

    /**
     * Writes skeleton.jointCount() positions to out. Allocation-free after the
     * first call on a thread (a per-thread scratch of joint rotations is kept);
     * thread-safe.
     */
    void pose(const float *row, Eigen::Vector3f *out) const;
    /** Same in double precision (tests compare against reference data). */
    void pose(const float *row, Eigen::Vector3d *out) const;

    /** Every frame: frameCount x jointCount x 3 floats, row-major. */
    std::vector<float> allPositions(const Motion &motion) const;

    const Skeleton &skeleton() const { return mSkeleton; }

private:
    /** Precomputed per joint so pose() does no lookups or branches on channel names. */
    struct JointOps {
        int parent = -1;
        int posColumn[3] = {-1, -1, -1}; ///< Motion column replacing offset x/y/z, or -1
        size_t firstRotation = 0;         ///< index into mRotations
        size_t rotationCount = 0;
        double offset[3] = {0, 0, 0};
        bool active = true;
    };
    struct RotationOp {
        int column = 0;
        std::uint8_t axis = 0;
    };
    template<typename S>
    void poseT(const float *row, Eigen::Matrix<S, 3, 1> *out) const;
    void build(const std::vector<int> *needed);

    Skeleton mSkeleton;
    std::vector<JointOps> mOps;
    std::vector<RotationOp> mRotations;
};

} // namespace mocapcut
