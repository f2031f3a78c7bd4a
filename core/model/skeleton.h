// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <QString>
#include <cstdint>
#include <vector>

namespace mocapcut {

/** One animated degree of freedom of a joint, as named in a BVH CHANNELS line. */
enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

/** True for the three rotation channels. */
constexpr bool isRotation(Channel c) { return c >= Channel::Xrotation; }
/** Axis index 0/1/2 of a channel (X/Y/Z). */
constexpr int channelAxis(Channel c) { return static_cast<int>(c) % 3; }

/**
 * A joint of the hierarchy. End Sites are kept as leaf joints with
 * isEndSite = true and no channels, so forward kinematics yields their
 * positions too and exported files can reproduce them.
 */
struct Joint {
    QString name;                   ///< as in the file (End Sites: the file's name or "<parent>_End")
    int parent = -1;                ///< index into Skeleton::joints(), -1 for a root
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<Channel> channels;  ///< in file order; rotations are composed in this order
    int firstChannel = 0;           ///< column of channels[0] in a Motion row
    bool isEndSite = false;
    bool endSiteNamed = false;      ///< the file gave the End Site a name
};

/** The joint hierarchy of a take. Parents always come before their children. */
class Skeleton {
public:
    Skeleton() = default;
    explicit Skeleton(std::vector<Joint> joints);

    const std::vector<Joint> &joints() const { return mJoints; }
    int jointCount() const { return static_cast<int>(mJoints.size()); }
    const Joint &joint(int i) const { return mJoints[static_cast<size_t>(i)]; }
    /** Total number of channels, i.e. the number of values per Motion row. */
    int channelCount() const { return mChannelCount; }
    /** Index of the joint with this exact name, or -1. */
    int indexOf(const QString &name) const;
    /** Indices of the direct children of joint i. */
    std::vector<int> children(int i) const;
    /** Number of non-End-Site joints. */
    int animatedJointCount() const;

    bool operator==(const Skeleton &o) const;
    bool operator!=(const Skeleton &o) const { return !(*this == o); }

private:
    std::vector<Joint> mJoints;
    int mChannelCount = 0;
};

} // namespace mocapcut
