// SPDX-License-Identifier: GPL-3.0-or-later
#include "seamblend.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Vector3d unitAxis(int axis)
{
    return Eigen::Vector3d::Unit(axis);
}

/** An angle (degrees) moved by whole turns to lie nearest `near`. */
double nearestTurn(double angle, double near)
{
    return angle + 360.0 * std::round((near - angle) / 360.0);
}

/** The rotation channels of one joint: Motion columns and axes, in file order. */
struct JointRotation {
    int columns[3] = {0, 0, 0};
    int axes[3] = {0, 0, 0};
    int count = 0;
    /** Three distinct axes: a proper Euler (Tait-Bryan) triple that a quaternion round-trips. */
    bool isTriple() const { return count == 3 && axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2]; }
};

Eigen::Quaterniond toQuaternion(const JointRotation &j, const float *row)
{
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int c = 0; c < j.count; ++c)  // intrinsic, in channel order (as ForwardKinematics composes)
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(row[j.columns[c]] * kDegToRad, unitAxis(j.axes[c])));
    return q;
}

/** Writes q as the joint's three angles, on the Euler branch nearest `near` (the frame's own angles). */
void writeAngles(const JointRotation &j, const Eigen::Quaterniond &q, const float *near, float *out)
{
    const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(j.axes[0], j.axes[1], j.axes[2]) / kDegToRad;
    // The other triple of the same rotation: (a + 180, 180 - b, c + 180) for Tait-Bryan angles.
    const Eigen::Vector3d alt(e[0] + 180.0, 180.0 - e[1], e[2] + 180.0);
    double best[3] = {0, 0, 0};
    double bestCost = -1;
    for (const Eigen::Vector3d &cand : {e, alt}) {
        double v[3], cost = 0;
        for (int c = 0; c < 3; ++c) {
            v[c] = nearestTurn(cand[c], near[j.columns[c]]);
            cost += std::abs(v[c] - near[j.columns[c]]);
        }
        if (bestCost < 0 || cost < bestCost) {
            bestCost = cost;
            std::copy(v, v + 3, best);
        }
    }
    for (int c = 0; c < 3; ++c)
        out[j.columns[c]] = static_cast<float>(best[c]);
}

double smoothstep(double x)
{
    return x * x * (3.0 - 2.0 * x);
}

} // namespace

Motion loopWithSeamBlend(const Take &take, int first, int last, int blendFrames)
{
    const Motion &motion = take.motion;
    Motion out = motion.slice(first, last);
    const int length = last - first + 1;
    blendFrames = std::clamp(blendFrames, 0, (length - 1) / 2);
    if (blendFrames == 0)
        return out;

    const Skeleton &skeleton = take.skeleton;
    std::vector<JointRotation> rotations;
    std::vector<int> positionColumns;  // every position channel
    int rootColumn[3] = {-1, -1, -1};  // the first root's position channels per axis
    for (int ji = 0; ji < skeleton.jointCount(); ++ji) {
        const Joint &joint = skeleton.joint(ji);
        JointRotation r;
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const int column = joint.firstChannel + static_cast<int>(c);
            if (isRotation(joint.channels[c])) {
                if (r.count < 3) {
                    r.columns[r.count] = column;
                    r.axes[r.count] = channelAxis(joint.channels[c]);
                }
                ++r.count;
            } else {
                positionColumns.push_back(column);
                if (ji == 0)
                    rootColumn[channelAxis(joint.channels[c])] = column;
            }
        }
        if (r.count > 0)
            rotations.push_back(r);
    }

    // The root's ground-plane travel over one loop: the target frames are where the next
    // pass of the loop will be.
    const int upAxis = take.upAxis == UpAxis::Z ? 2 : 1;
    double travel[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        if (a == upAxis || rootColumn[a] < 0)
            continue;
        travel[a] = first + length < motion.frameCount()
            ? double(motion.value(first + length, rootColumn[a])) - motion.value(first, rootColumn[a])
            : (double(motion.value(last, rootColumn[a])) - motion.value(first, rootColumn[a])) * length / std::max(1, length - 1);
    }

    const bool leadIn = first - blendFrames >= 1;
    for (int k = 1; k <= blendFrames; ++k) {
        const int own = length - blendFrames + k - 1;  // index in out
        const int target = leadIn ? first - blendFrames + k - 1 : first;
        const double w = leadIn ? smoothstep(double(k) / blendFrames) : double(k) / (blendFrames + 1);
        const float *from = motion.row(first + own);
        const float *to = motion.row(target);
        float *dst = out.row(own);
        for (const JointRotation &r : rotations) {
            if (r.isTriple()) {
                const Eigen::Quaterniond q = toQuaternion(r, from).slerp(w, toQuaternion(r, to));
                writeAngles(r, q, from, dst);
            } else {
                for (int c = 0; c < std::min(r.count, 3); ++c) {
                    const double a = from[r.columns[c]], b = nearestTurn(to[r.columns[c]], a);
                    dst[r.columns[c]] = static_cast<float>(a + w * (b - a));
                }
            }
        }
        for (int column : positionColumns) {
            double b = to[column];
            for (int a = 0; a < 3; ++a)
                if (column == rootColumn[a])
                    b += travel[a];
            dst[column] = static_cast<float>(from[column] + w * (b - from[column]));
        }
    }
    return out;
}

} // namespace mocapcut
