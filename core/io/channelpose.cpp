// SPDX-License-Identifier: GPL-3.0-or-later
#include "channelpose.h"

#include <cmath>

namespace mocapcut {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool hasChannel(const Joint &joint, bool rotation)
{
    for (Channel c : joint.channels)
        if (isRotation(c) == rotation)
            return true;
    return false;
}

} // namespace

Eigen::Quaterniond channelRotation(const Joint &joint, const float *row)
{
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (size_t c = 0; c < joint.channels.size(); ++c)
        if (isRotation(joint.channels[c]))
            q = q * Eigen::Quaterniond(Eigen::AngleAxisd(row[joint.firstChannel + static_cast<int>(c)] * kDegToRad,
                                                         Eigen::Vector3d::Unit(channelAxis(joint.channels[c]))));
    return q;
}

Eigen::Vector3d channelTranslation(const Joint &joint, const float *row)
{
    Eigen::Vector3d t = joint.offset;
    for (size_t c = 0; c < joint.channels.size(); ++c)
        if (!isRotation(joint.channels[c]))
            t[channelAxis(joint.channels[c])] = row[joint.firstChannel + static_cast<int>(c)];
    return t;
}

bool hasRotationChannel(const Joint &joint) { return hasChannel(joint, true); }
bool hasPositionChannel(const Joint &joint) { return hasChannel(joint, false); }

} // namespace mocapcut
