// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mocapcut {

/**
 * Key reduction for animation curves that importers interpolate linearly between keys
 * (FBX as Blender, Assimp and the FBX SDK read it): of a joint's per-frame values the
 * frames to keep as keys so that every dropped frame is reproduced within a tolerance.
 * The first and last frame are always kept, so the curves span the clip. The three
 * components of a node share their key frames, because importers take the union of
 * the key times of a curve node (Assimp) or of a bone (Blender) and evaluate every
 * curve there: with shared keys what they rebuild is exactly what is checked here.
 * Deterministic: a greedy scan that extends each segment while it still fits.
 */

/**
 * Keys for XYZ Euler angles in degrees (FBX's eEulerXYZ, R = Rz·Ry·Rx), kept continuous:
 * exact are the frames' own angles, written the values the file holds for them (exact
 * rounded, see quantized(); the same as exact when not given). A dropped frame fits when,
 * at its fraction between the neighbouring keys' written values, each of these is within
 * toleranceDegrees of the frame's exact rotation: the angles interpolated linearly (per
 * component), the rotation slerped between the keys' rotations (Assimp turns the keys
 * into quaternions and MocapCut's reader slerps between them) and the one interpolated
 * linearly as a quaternion and normalised (Blender's F-curves).
 */
std::vector<int> rotationKeyFrames(const std::vector<Eigen::Vector3f> &exact, double toleranceDegrees,
                                   const std::vector<Eigen::Vector3f> *written = nullptr);

/** Key frames for each of the three curves of a node, each sorted and starting at 0. */
using CurveKeyFrames = std::array<std::vector<int>, 3>;

/**
 * Keys for XYZ Euler angles in degrees as rotationKeyFrames(), but each curve keeps its own:
 * a component that moves slowly or not at all needs fewer keys than the one that moves
 * most. Importers then evaluate every curve at the union of the node's key times, so what
 * is checked, at every frame that is not a key of all three curves, is what each of them
 * rebuilds: the rotation of the three curves interpolated linearly (the FBX SDK, and the
 * values Blender and Assimp take at the union's times) within toleranceDegrees of the exact
 * one, each angle within toleranceDegrees too, and between two times of the union the
 * rotation slerped (Assimp, MocapCut's reader) and the one of the normalised linear
 * quaternion (Blender's F-curves). Where that fails the frame becomes a key of every curve,
 * until nothing fails. A curve whose written value is the same at every frame keeps only
 * the first and last.
 */
CurveKeyFrames rotationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double toleranceDegrees,
                                         const std::vector<Eigen::Vector3f> *written = nullptr);

/**
 * Keys for translations, each curve its own: linear interpolation is per component in
 * every importer, so each curve only has to hold its own frames within tolerance.
 */
CurveKeyFrames translationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double tolerance,
                                            const std::vector<Eigen::Vector3f> *written = nullptr);

/** Keys for translations: every component of a dropped frame within tolerance of linear interpolation. */
std::vector<int> translationKeyFrames(const std::vector<Eigen::Vector3f> &exact, double tolerance,
                                      const std::vector<Eigen::Vector3f> *written = nullptr);

/**
 * values rounded to multiples of step (a power of two): float values with their low
 * mantissa bits zero, which zlib stores in about two thirds of the bytes (FBX key values
 * of CMU takes: 2.4 bytes a value at a step of 1/1024 instead of 3.5).
 */
std::vector<Eigen::Vector3f> quantized(const std::vector<Eigen::Vector3f> &values, double step);

/** The rotation of XYZ Euler angles in degrees, X applied first (R = Rz(c)·Ry(b)·Rx(a)). */
Eigen::Matrix3d rotationOfEulerXyzDegrees(const Eigen::Vector3d &degrees);

} // namespace mocapcut
