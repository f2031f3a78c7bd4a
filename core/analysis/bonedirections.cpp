// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonedirections.h"

#include "forwardkinematics.h"

#include <Eigen/Geometry>

namespace mocapcut {

namespace {

bool mapFits(const Take &take, const BoneMap &map)
{
    bool ok = map.isComplete() && take.motion.channelCount() == take.skeleton.channelCount();
    for (const BoneRef &b : map.bones)
        ok = ok && b.from < take.skeleton.jointCount() && b.to < take.skeleton.jointCount();
    return ok;
}

std::vector<int> jointsOf(const BoneMap &map)
{
    std::vector<int> needed;
    for (const BoneRef &b : map.bones) {
        needed.push_back(b.from);
        needed.push_back(b.to);
    }
    return needed;
}

} // namespace

std::vector<float> restBoneLengths(const Take &take, const BoneMap &map)
{
    if (!mapFits(take, map))
        return {};
    const ForwardKinematics fk(take.skeleton, jointsOf(map));
    const std::vector<float> rest(static_cast<size_t>(take.skeleton.channelCount()), 0.0f);
    std::vector<Eigen::Vector3d> positions(take.skeleton.joints().size(), Eigen::Vector3d::Zero());
    fk.pose(rest.data(), positions.data());
    std::vector<float> out;
    for (const BoneRef &b : map.bones)
        out.push_back(static_cast<float>((positions[static_cast<size_t>(b.to)] - positions[static_cast<size_t>(b.from)]).norm()));
    return out;
}

std::vector<float> computeBoneDirections(const Take &take, const BoneMap &map)
{
    const Skeleton &skeleton = take.skeleton;
    const Motion &motion = take.motion;
    if (!mapFits(take, map))
        return {};
    const ForwardKinematics fk(skeleton, jointsOf(map));
    const int n = motion.frameCount();
    std::vector<float> out(static_cast<size_t>(n) * kBoneDirectionDims, 0.0f);
    std::vector<Eigen::Vector3f> positions(skeleton.joints().size(), Eigen::Vector3f::Zero());
    const BoneRef central = map.bone(FeatureBone::Central);
    const BoneRef lt = map.bone(FeatureBone::LeftThigh), rt = map.bone(FeatureBone::RightThigh);
    auto at = [&](int joint) { return positions[static_cast<size_t>(joint)].cast<double>(); };
    float *row = out.data();
    for (int f = 0; f < n; ++f, row += kBoneDirectionDims) {
        fk.pose(motion.row(f), positions.data());
        Eigen::Vector3d y = at(central.to) - at(central.from);
        y = y.norm() > 0.0 ? Eigen::Vector3d(y.normalized()) : Eigen::Vector3d::UnitY();
        Eigen::Vector3d x = at(lt.from) - at(rt.from);
        x -= x.dot(y) * y;
        x = x.norm() > 0.0 ? Eigen::Vector3d(x.normalized()) : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d z = x.cross(y);
        for (size_t k = 0; k < kLimbBoneCount; ++k) {
            const BoneRef b = map.bones[k];
            Eigen::Vector3d u = at(b.to) - at(b.from);
            u = u.norm() > 0.0 ? Eigen::Vector3d(u.normalized()) : Eigen::Vector3d::Zero();
            row[3 * k] = static_cast<float>(u.dot(x));
            row[3 * k + 1] = static_cast<float>(u.dot(y));
            row[3 * k + 2] = static_cast<float>(u.dot(z));
        }
    }
    return out;
}

} // namespace mocapcut
