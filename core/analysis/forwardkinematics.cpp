// SPDX-License-Identifier: GPL-3.0-or-later
#include "forwardkinematics.h"

#include <cmath>

namespace mocapcut {

ForwardKinematics::ForwardKinematics(const Skeleton &skeleton)
    : mSkeleton(skeleton)
{
    build(nullptr);
}

ForwardKinematics::ForwardKinematics(const Skeleton &skeleton, const std::vector<int> &needed)
    : mSkeleton(skeleton)
{
    build(&needed);
}

void ForwardKinematics::build(const std::vector<int> *needed)
{
    const int n = mSkeleton.jointCount();
    mOps.assign(mSkeleton.joints().size(), JointOps());
    if (needed) {
        for (JointOps &op : mOps)
            op.active = false;
        for (int j : *needed) {
            for (int k = j; k >= 0 && k < n && !mOps[static_cast<size_t>(k)].active;
                 k = mSkeleton.joint(k).parent)
                mOps[static_cast<size_t>(k)].active = true;
        }
    }
    for (size_t j = 0; j < mOps.size(); ++j) {
        const Joint &joint = mSkeleton.joints()[j];
        JointOps &op = mOps[j];
        op.parent = joint.parent;
        for (int a = 0; a < 3; ++a)
            op.offset[a] = joint.offset[a];
        op.firstRotation = mRotations.size();
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const Channel ch = joint.channels[c];
            const int column = joint.firstChannel + static_cast<int>(c);
            if (isRotation(ch))
                mRotations.push_back({column, static_cast<std::uint8_t>(channelAxis(ch))});
            else
                op.posColumn[channelAxis(ch)] = column;
        }
        op.rotationCount = mRotations.size() - op.firstRotation;
    }
}

namespace {

template<typename S>
std::vector<Eigen::Matrix<S, 3, 3>> &rotationScratch()
{
    // One per thread so pose() is const, thread-safe and allocation-free once warm.
    thread_local std::vector<Eigen::Matrix<S, 3, 3>> scratch;
    return scratch;
}

} // namespace

template<typename S>
void ForwardKinematics::poseT(const float *row, Eigen::Matrix<S, 3, 1> *out) const
{
    using Mat3 = Eigen::Matrix<S, 3, 3>;
    using Vec3 = Eigen::Matrix<S, 3, 1>;
    std::vector<Mat3> &world = rotationScratch<S>();
    if (world.size() < mOps.size())
        world.resize(mOps.size());
    const S degToRad = S(M_PI / 180.0);

    for (size_t j = 0; j < mOps.size(); ++j) {
        const JointOps &op = mOps[j];
        if (!op.active)
            continue;
        Vec3 t(S(op.offset[0]), S(op.offset[1]), S(op.offset[2]));
        for (int a = 0; a < 3; ++a)
            if (op.posColumn[a] >= 0)
                t[a] = S(row[op.posColumn[a]]);
        Mat3 &r = world[j];
        if (op.parent < 0) {
            out[j] = t;
            r.setIdentity();
        } else {
            const Mat3 &pr = world[static_cast<size_t>(op.parent)];
            out[j] = out[op.parent] + pr * t;
            r = pr;
        }
        // Intrinsic composition in file order: R = R_1 * R_2 * R_3, applied as
        // successive right-multiplications. Right-multiplying by an elementary
        // rotation about axis a only mixes the two other columns i, j.
        for (size_t k = 0; k < op.rotationCount; ++k) {
            const RotationOp &rot = mRotations[op.firstRotation + k];
            const S angle = S(row[rot.column]) * degToRad;
            const S c = std::cos(angle);
            const S s = std::sin(angle);
            const int ci = (rot.axis + 1) % 3;
            const int cj = (rot.axis + 2) % 3;
            const Vec3 colI = r.col(ci);
            const Vec3 colJ = r.col(cj);
            r.col(ci) = c * colI + s * colJ;
            r.col(cj) = c * colJ - s * colI;
        }
    }
}

void ForwardKinematics::pose(const float *row, Eigen::Vector3f *out) const
{
    poseT<float>(row, out);
}

void ForwardKinematics::pose(const float *row, Eigen::Vector3d *out) const
{
    poseT<double>(row, out);
}

std::vector<float> ForwardKinematics::allPositions(const Motion &motion) const
{
    const size_t joints = mOps.size();
    std::vector<float> result(static_cast<size_t>(motion.frameCount()) * joints * 3, 0.0f);
    std::vector<Eigen::Vector3f> frame(joints, Eigen::Vector3f::Zero());
    float *dst = result.data();
    for (int f = 0; f < motion.frameCount(); ++f, dst += joints * 3) {
        pose(motion.row(f), frame.data());
        for (size_t j = 0; j < joints; ++j) {
            dst[3 * j] = frame[j].x();
            dst[3 * j + 1] = frame[j].y();
            dst[3 * j + 2] = frame[j].z();
        }
    }
    return result;
}

} // namespace mocapcut
