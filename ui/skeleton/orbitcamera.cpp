// SPDX-License-Identifier: GPL-3.0-or-later
#include "orbitcamera.h"

#include <QtMath>
#include <algorithm>
#include <cmath>

namespace mocapcut {

void OrbitCamera::setYaw(float degrees)
{
    // Keep the angle small so float precision never degrades after long orbits.
    mYaw = std::fmod(degrees, 360.0f);
}

void OrbitCamera::setPitch(float degrees)
{
    mPitch = std::clamp(degrees, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::setDistance(float distance)
{
    mDistance = std::clamp(distance, mMinDistance, mMaxDistance);
}

void OrbitCamera::setDistanceLimits(float minDistance, float maxDistance)
{
    mMinDistance = std::max(minDistance, 1.0e-6f);
    mMaxDistance = std::max(maxDistance, mMinDistance);
    setDistance(mDistance);
}

QVector3D OrbitCamera::eye() const
{
    return mTarget - forward() * mDistance;
}

QVector3D OrbitCamera::forward() const
{
    const float yaw = qDegreesToRadians(mYaw);
    const float pitch = qDegreesToRadians(mPitch);
    // The eye sits at (sin yaw, sin pitch, cos yaw) from the target; forward points back at it.
    return -QVector3D(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

QVector3D OrbitCamera::right() const
{
    const float yaw = qDegreesToRadians(mYaw);
    return QVector3D(std::cos(yaw), 0.0f, -std::sin(yaw));
}

QVector3D OrbitCamera::up() const
{
    return QVector3D::crossProduct(right(), forward());
}

float OrbitCamera::nearPlane() const
{
    // Relative to the distance so zooming in close never clips the skeleton,
    // but never so small that a 24-bit depth buffer loses the floor.
    return std::max(mDistance * 0.01f, (mDistance + mSceneRadius) * 1.0e-4f);
}

float OrbitCamera::farPlane() const
{
    return (mDistance + mSceneRadius) * 20.0f;
}

QMatrix4x4 OrbitCamera::viewMatrix() const
{
    QMatrix4x4 m;
    m.lookAt(eye(), mTarget, up());
    return m;
}

QMatrix4x4 OrbitCamera::projectionMatrix(float aspect) const
{
    QMatrix4x4 m;
    m.perspective(mFov, aspect > 0.0f ? aspect : 1.0f, nearPlane(), farPlane());
    return m;
}

void OrbitCamera::orbit(float dxPixels, float dyPixels)
{
    // Dragging right turns the scene right, i.e. the eye moves left around it.
    setYaw(mYaw - dxPixels * kDegreesPerPixel);
    setPitch(mPitch + dyPixels * kDegreesPerPixel);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, int viewportHeight)
{
    if (viewportHeight <= 0)
        return;
    const float worldPerPixel = 2.0f * mDistance * std::tan(qDegreesToRadians(mFov) * 0.5f) / viewportHeight;
    mTarget += (-right() * dxPixels + up() * dyPixels) * worldPerPixel;
}

void OrbitCamera::zoom(float steps)
{
    setDistance(mDistance * std::pow(kZoomPerStep, steps));
}

void OrbitCamera::fitBox(const QVector3D &boxMin, const QVector3D &boxMax, float aspect)
{
    const QVector3D center = (boxMin + boxMax) * 0.5f;
    const float radius = std::max((boxMax - boxMin).length() * 0.5f, 1.0e-4f);
    const float tanV = std::tan(qDegreesToRadians(mFov) * 0.5f);
    const float tanH = tanV * (aspect > 0.0f ? aspect : 1.0f);
    mSceneRadius = radius;
    mTarget = center;
    setDistanceLimits(radius * 0.05f, radius * 200.0f);
    // Tight fit of the eight corners for the current orientation (a bounding
    // sphere leaves a tall skeleton small in the middle of the view). With the
    // eye at centre - forward * d, a corner at p - centre = (x, y) in the
    // camera's right/up axes and z along forward is inside the frustum when
    // |x| <= (d + z) tanH and |y| <= (d + z) tanV.
    const QVector3D r = right(), u = up(), f = forward();
    float needed = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const QVector3D c(i & 1 ? boxMax.x() : boxMin.x(), i & 2 ? boxMax.y() : boxMin.y(),
                          i & 4 ? boxMax.z() : boxMin.z());
        const QVector3D p = c - center;
        const float z = QVector3D::dotProduct(p, f);
        needed = std::max({needed, std::abs(QVector3D::dotProduct(p, r)) / tanH - z,
                           std::abs(QVector3D::dotProduct(p, u)) / tanV - z});
    }
    // Margin keeps the figure off the border; never closer than the near plane allows.
    setDistance(std::max(needed * 1.08f, radius * 1.2f));
}

} // namespace mocapcut
