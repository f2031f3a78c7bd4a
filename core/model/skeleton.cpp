// SPDX-License-Identifier: GPL-3.0-or-later
#include "skeleton.h"

namespace mocapcut {

Skeleton::Skeleton(std::vector<Joint> joints)
    : mJoints(std::move(joints))
{
    int column = 0;
    for (Joint &j : mJoints) {
        j.firstChannel = column;
        column += static_cast<int>(j.channels.size());
    }
    mChannelCount = column;
}

int Skeleton::indexOf(const QString &name) const
{
    for (size_t i = 0; i < mJoints.size(); ++i)
        if (mJoints[i].name == name)
            return static_cast<int>(i);
    return -1;
}

std::vector<int> Skeleton::children(int i) const
{
    std::vector<int> result;
    for (size_t c = 0; c < mJoints.size(); ++c)
        if (mJoints[c].parent == i)
            result.push_back(static_cast<int>(c));
    return result;
}

int Skeleton::animatedJointCount() const
{
    int n = 0;
    for (const Joint &j : mJoints)
        n += j.isEndSite ? 0 : 1;
    return n;
}

bool Skeleton::operator==(const Skeleton &o) const
{
    if (mJoints.size() != o.mJoints.size())
        return false;
    for (size_t i = 0; i < mJoints.size(); ++i) {
        const Joint &a = mJoints[i];
        const Joint &b = o.mJoints[i];
        if (a.name != b.name || a.parent != b.parent || a.channels != b.channels
            || a.isEndSite != b.isEndSite || (a.offset - b.offset).cwiseAbs().maxCoeff() > 1e-9)
            return false;
    }
    return true;
}

} // namespace mocapcut
