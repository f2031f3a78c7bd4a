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
    const float halfV = qDegreesToRadians(mFov) * 0.5f;
    const float halfH = std::atan(std::tan(halfV) * (aspect > 0.0f ? aspect : 1.0f));
    const float halfMin = std::min(halfV, halfH);
    mSceneRadius = radius;
    mTarget = center;
    // The sphere touches the frustum planes at distance r / sin(half angle); a
    // small margin keeps the skeleton off the widget border.
    setDistanceLimits(radius * 0.05f, radius * 200.0f);
    setDistance(radius / std::sin(halfMin) * 1.05f);
}

} // namespace mocapcut
