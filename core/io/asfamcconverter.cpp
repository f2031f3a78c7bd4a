// SPDX-License-Identifier: GPL-3.0-or-later
#include "asfamcconverter.h"

#include <Eigen/Geometry>
#include <QString>
#include <cmath>

namespace mocapcut {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

} // namespace

Eigen::Matrix3d asfAxisRotation(int axis, double radians)
{
    return Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

Eigen::Matrix3d asfBoneAxis(const AsfBone &bone)
{
    Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
    for (int axis : bone.axisOrder)
        c = asfAxisRotation(axis, bone.axisAngles[axis]) * c;
    return c;
}

Eigen::Vector3d asfEulerZxy(const Eigen::Matrix3d &r)
{
    return eulerZxy(r);
}

AsfAmcConverter::AsfAmcConverter(const AsfSkeleton &asf)
    : mAsf(asf)
{
    std::vector<Joint> joints;
    std::vector<BoneChannels> channels;
    int column = 0;
    // Pre-order walk, children in :hierarchy order, so parents precede children.
    std::vector<std::pair<int, int>> stack{{0, -1}}; // bone, parent joint
    while (!stack.empty()) {
        const auto [b, parentJoint] = stack.back();
        stack.pop_back();
        const AsfBone &bone = asf.bones[static_cast<size_t>(b)];
        Joint j;
        j.name = QString::fromStdString(bone.name);
        j.parent = parentJoint;
        BoneChannels bc;
        bc.bone = b;
        bc.axis = asfBoneAxis(bone);
        if (b == 0) {
            j.offset = asf.rootPosition;
        } else {
            const AsfBone &parent = asf.bones[static_cast<size_t>(bone.parent)];
            j.offset = parent.direction * parent.length;
        }
        bc.restOffset = j.offset;
        bool rotates = b == 0, translates = b == 0;
        for (AsfDof d : bone.dofs)
            (asfIsRotation(d) ? rotates : translates) = true;
        if (translates) {
            bc.positionColumn = column;
            j.channels.insert(j.channels.end(), {Channel::Xposition, Channel::Yposition, Channel::Zposition});
            column += 3;
        }
        if (rotates) {
            bc.rotationColumn = column;
            j.channels.insert(j.channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
            column += 3;
        }
        const int jointIndex = static_cast<int>(joints.size());
        joints.push_back(j);
        if (rotates || translates)
            channels.push_back(bc);
        if (bone.children.empty()) {
            Joint end;
            end.name = j.name + QStringLiteral("_End");
            end.parent = jointIndex;
            end.offset = bone.direction * bone.length;
            end.isEndSite = true;
            joints.push_back(end);
        }
        for (auto it = bone.children.rbegin(); it != bone.children.rend(); ++it)
            stack.push_back({*it, jointIndex});
    }
    mSkeleton = Skeleton(std::move(joints));
    mChannels = std::move(channels);
}

void AsfAmcConverter::convert(const double *values, float *row)
{
    for (BoneChannels &bc : mChannels) {
        const AsfBone &bone = mAsf.bones[static_cast<size_t>(bc.bone)];
        const double *v = values + bone.firstValue;
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        for (size_t k = 0; k < bone.dofs.size(); ++k) {
            const AsfDof d = bone.dofs[k];
            if (asfIsRotation(d))
                m = asfAxisRotation(asfDofAxis(d), v[k]) * m;
            else
                t[asfDofAxis(d)] = v[k];
        }
        if (bc.positionColumn >= 0) {
            // The root translates in global axes; other bones in their axis frame.
            const Eigen::Vector3d p = bc.restOffset + (bc.bone == 0 ? t : Eigen::Vector3d(bc.axis * t));
            for (int i = 0; i < 3; ++i)
                row[bc.positionColumn + i] = static_cast<float>(p[i]);
        }
        if (bc.rotationColumn >= 0) {
            const Eigen::Matrix3d local = bc.axis * m * bc.axis.transpose();
            const Eigen::Vector3d e = bc.euler.next(local);
            for (int i = 0; i < 3; ++i)
                row[bc.rotationColumn + i] = static_cast<float>(e[i] * kRadToDeg);
        }
    }
}

} // namespace mocapcut
