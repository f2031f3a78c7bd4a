// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "skeletonmesh.h"

#include "analysis/bonemap.h"
#include "model/skeleton.h"
#include "model/take.h"

#include <Eigen/Core>
#include <QColor>
#include <memory>
#include <vector>

namespace mocapcut {

class ForwardKinematics;
class Motion;

/**
 * CPU side of the skeleton view: turns a Motion row into capsule instances in
 * view space (always Y up; Z-up files are rotated here), and measures the
 * take once (bounds, floor height, size, facing) so the camera, grid and bone
 * thickness adapt to the file's units.
 *
 * setTake() allocates everything; writePose() is allocation-free.
 */
class SkeletonMeshScene {
public:
    SkeletonMeshScene();
    ~SkeletonMeshScene();
    SkeletonMeshScene(const SkeletonMeshScene &) = delete;
    SkeletonMeshScene &operator=(const SkeletonMeshScene &) = delete;

    void setTake(const Skeleton &skeleton, const Motion *motion, UpAxis up, const BoneMap &map);
    void clear();
    bool isEmpty() const { return mMotion == nullptr || mFrameCount <= 0; }
    int frameCount() const { return mFrameCount; }

    /** Number of instances one pose writes (bones, then joints). */
    int instancesPerPose() const { return static_cast<int>(mBones.size() + mJoints.size()); }

    /**
     * Runs FK for the row (clamped) and writes instancesPerPose() instances.
     * With a tint, every instance takes that colour (ghost poses); alpha is
     * written to every instance.
     */
    void writePose(int frame, CapsuleInstance *out, const QColor *tint = nullptr, float alpha = 1.0f);
    /** Root position (view space) of the last writePose(). */
    Eigen::Vector3f lastRoot() const { return mLastRoot; }

    /** Bounds of the whole motion (sampled frames), view space, bone thickness included. */
    Eigen::Vector3f boundsMin() const { return mBoundsMin; }
    Eigen::Vector3f boundsMax() const { return mBoundsMax; }
    /** Height of the floor plane (view-space Y): where the feet stand. */
    float floorHeight() const { return mFloor; }
    /** Characteristic size of the character (about its height) in file units. */
    float characterSize() const { return mSize; }
    float boneRadius() const { return mRadius; }
    /** Horizontal unit vector the character faces at the first frame. */
    Eigen::Vector3f facing() const { return mFacing; }

    /** Maps a point from the file's axes to the view's Y-up axes. */
    static Eigen::Vector3f toView(const Eigen::Vector3f &p, UpAxis up);

    /**
     * Colours the bones by the feature bone of map they belong to (the rest neutral); the
     * bones from highlight.from down to highlight.to stand out (the bone-mapping dialog's
     * current row). Takes effect with the next writePose().
     */
    void colourBones(const Skeleton &skeleton, const BoneMap &map, BoneRef highlight = {});

    /** Which feature bone each skeleton bone (by child joint) belongs to, -1 if none. */
    static std::vector<int> featureOfJoint(const Skeleton &skeleton, const BoneMap &map);

private:
    struct Bone {
        size_t parent;
        size_t child;
        float radiusA;
        float radiusB;
        float color[3];
    };
    struct Sphere {
        size_t joint;
        float radius;
        float color[3];
    };

    void computePose(int frame);
    void measure(const Skeleton &skeleton, const BoneMap &map);
    void buildBones(const Skeleton &skeleton, const BoneMap &map);

    std::unique_ptr<ForwardKinematics> mFk;
    const Motion *mMotion = nullptr;
    int mFrameCount = 0;
    UpAxis mUp = UpAxis::Y;
    std::vector<Eigen::Vector3f> mPositions;
    std::vector<Bone> mBones;
    std::vector<Sphere> mJoints;
    Eigen::Vector3f mLastRoot = Eigen::Vector3f::Zero();
    Eigen::Vector3f mBoundsMin = Eigen::Vector3f::Zero();
    Eigen::Vector3f mBoundsMax = Eigen::Vector3f::Zero();
    Eigen::Vector3f mFacing = Eigen::Vector3f(0, 0, 1);
    float mFloor = 0.0f;
    float mSize = 1.0f;
    float mRadius = 0.02f;
};

} // namespace mocapcut
