#pragma once

#include "io/loaderror.h"
#include "model/motion.h"
#include "model/skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace mocapcut {

/**
 * World positions of every joint (End Sites included) from a Motion row.
 * Each joint's rotation is composed in its own CHANNELS order (intrinsic, as
 * BVH means it); position channels replace the offset component they name.
 * Positions stay in the file's own axes and units.
 */
class ForwardKinematics {
public:
    explicit ForwardKinematics(const Skeleton &skeleton);

    /** Writes skeleton.jointCount() positions to out. Allocation-free: call it per frame. */
    void pose(const float *row, Eigen::Vector3f *out) const;
    /** Same in double precision (tests compare against reference data). */
    void pose(const float *row, Eigen::Vector3d *out) const;

    /** Every frame: frameCount x jointCount x 3 floats, row-major. */
    std::vector<float> allPositions(const Motion &motion) const;

    const Skeleton &skeleton() const { return mSkeleton; }

private:
    Skeleton mSkeleton;
};

} // namespace mocapcut
