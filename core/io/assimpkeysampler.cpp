// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimpkeysampler.h"

#include <assimp/anim.h>

#include <cmath>

namespace mocapcut {

namespace {

Eigen::Vector3d toEigen(const aiVector3D &v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond toEigen(const aiQuaternion &q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized(); }

bool finite(const aiVector3D &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const aiQuaternion &q)
{
    // A zero quaternion is no rotation at all; normalising it would give NaN.
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)
        && (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z) > 1e-12;
}

/** Index i with keys[i].mTime <= t < keys[i+1].mTime, advancing cursor; fraction in [0, 1]. */
template<typename Key>
unsigned bracket(const Key *keys, unsigned count, double t, unsigned &cursor, double &fraction)
{
    while (cursor + 1 < count && keys[cursor + 1].mTime <= t)
        ++cursor;
    fraction = 0.0;
    if (cursor + 1 < count && t > keys[cursor].mTime) {
        const double span = keys[cursor + 1].mTime - keys[cursor].mTime;
        if (span > 0)
            fraction = std::min(1.0, (t - keys[cursor].mTime) / span);
    }
    return cursor;
}

} // namespace

AssimpKeySampler::AssimpKeySampler(const aiNodeAnim *channel, const Eigen::Vector3d &restPosition,
                                   const Eigen::Quaterniond &restRotation)
    : mChannel(channel), mRestPosition(restPosition), mRestRotation(restRotation)
{
}

Eigen::Vector3d AssimpKeySampler::position(double ticks)
{
    if (!mChannel || mChannel->mNumPositionKeys == 0 || !mChannel->mPositionKeys)
        return mRestPosition;
    double f = 0;
    const unsigned i = bracket(mChannel->mPositionKeys, mChannel->mNumPositionKeys, ticks, mPositionCursor, f);
    const Eigen::Vector3d a = toEigen(mChannel->mPositionKeys[i].mValue);
    if (f == 0.0)
        return a;
    return a + f * (toEigen(mChannel->mPositionKeys[i + 1].mValue) - a);
}

Eigen::Quaterniond AssimpKeySampler::rotation(double ticks)
{
    if (!mChannel || mChannel->mNumRotationKeys == 0 || !mChannel->mRotationKeys)
        return mRestRotation;
    double f = 0;
    const unsigned i = bracket(mChannel->mRotationKeys, mChannel->mNumRotationKeys, ticks, mRotationCursor, f);
    const Eigen::Quaterniond a = toEigen(mChannel->mRotationKeys[i].mValue);
    if (f == 0.0)
        return a;
    return a.slerp(f, toEigen(mChannel->mRotationKeys[i + 1].mValue));
}

bool AssimpKeySampler::checkKeys(const aiNodeAnim &channel)
{
    if ((channel.mNumPositionKeys && !channel.mPositionKeys) || (channel.mNumRotationKeys && !channel.mRotationKeys))
        return false;
    for (unsigned i = 0; i < channel.mNumPositionKeys; ++i) {
        const aiVectorKey &k = channel.mPositionKeys[i];
        if (!std::isfinite(k.mTime) || !finite(k.mValue) || (i > 0 && k.mTime < channel.mPositionKeys[i - 1].mTime))
            return false;
    }
    for (unsigned i = 0; i < channel.mNumRotationKeys; ++i) {
        const aiQuatKey &k = channel.mRotationKeys[i];
        if (!std::isfinite(k.mTime) || !finite(k.mValue) || (i > 0 && k.mTime < channel.mRotationKeys[i - 1].mTime))
            return false;
    }
    return true;
}

bool AssimpKeySampler::positionIsConstant(const aiNodeAnim &channel, double tolerance)
{
    for (unsigned i = 1; i < channel.mNumPositionKeys; ++i)
        if ((toEigen(channel.mPositionKeys[i].mValue) - toEigen(channel.mPositionKeys[0].mValue)).cwiseAbs().maxCoeff() > tolerance)
            return false;
    return true;
}

bool AssimpKeySampler::isConstant(const aiNodeAnim &channel, double positionTolerance)
{
    if (!positionIsConstant(channel, positionTolerance))
        return false;
    for (unsigned i = 1; i < channel.mNumRotationKeys; ++i)
        if (toEigen(channel.mRotationKeys[i].mValue).angularDistance(toEigen(channel.mRotationKeys[0].mValue)) > 1e-6)
            return false;
    return true;
}

} // namespace mocapcut
