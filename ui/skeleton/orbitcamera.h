// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMatrix4x4>
#include <QVector3D>

namespace mocapcut {

/**
 * Turntable camera around a target point, Y up. Pure math so it is testable
 * without a GL context; the skeleton view feeds it pixel deltas.
 *
 * yaw is the angle of the eye around +Y (0 = eye on +Z looking towards -Z),
 * pitch the elevation of the eye above the target's horizontal plane.
 */
class OrbitCamera {
public:
    OrbitCamera() = default;

    QVector3D target() const { return mTarget; }
    void setTarget(const QVector3D &target) { mTarget = target; }
    /** Degrees. */
    float yaw() const { return mYaw; }
    void setYaw(float degrees);
    /** Degrees, kept within [-kMaxPitch, kMaxPitch] so the view never flips. */
    float pitch() const { return mPitch; }
    void setPitch(float degrees);
    float distance() const { return mDistance; }
    /** Clamped to the distance limits. */
    void setDistance(float distance);
    void setDistanceLimits(float minDistance, float maxDistance);
    float minDistance() const { return mMinDistance; }
    float maxDistance() const { return mMaxDistance; }
    /** Vertical field of view in degrees. */
    float fieldOfView() const { return mFov; }
    void setFieldOfView(float degrees) { mFov = degrees; }
    /** Radius of the content around the target; sets the near/far planes. */
    void setSceneRadius(float radius) { mSceneRadius = radius; }
    float sceneRadius() const { return mSceneRadius; }

    QVector3D eye() const;
    /** Unit vectors of the camera frame in world space. */
    QVector3D forward() const;
    QVector3D right() const;
    QVector3D up() const;

    float nearPlane() const;
    float farPlane() const;
    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix(float aspect) const;

    /** Turntable rotation from a mouse drag (pixels). */
    void orbit(float dxPixels, float dyPixels);
    /** Moves the target in the view plane so the point under the cursor follows it. */
    void pan(float dxPixels, float dyPixels, int viewportHeight);
    /** Dolly towards (steps > 0) or away from the target; one wheel notch = 1 step. */
    void zoom(float steps);
    /**
     * Aims at the box centre and backs off until all eight corners are inside
     * the frustum for the current yaw/pitch (with a small margin). Also adapts
     * the distance limits and the scene radius to the box size.
     */
    void fitBox(const QVector3D &boxMin, const QVector3D &boxMax, float aspect);

    static constexpr float kMaxPitch = 89.0f;
    static constexpr float kDegreesPerPixel = 0.4f;
    static constexpr float kZoomPerStep = 0.85f;

private:
    QVector3D mTarget;
    float mYaw = 30.0f;
    float mPitch = 15.0f;
    float mDistance = 5.0f;
    float mMinDistance = 0.01f;
    float mMaxDistance = 1.0e5f;
    float mFov = 40.0f;
    float mSceneRadius = 1.0f;
};

} // namespace mocapcut
