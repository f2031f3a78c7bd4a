// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mocapcut {

/**
 * Key reduction for animation curves that importers interpolate linearly between keys
 * (FBX as Blender, Assimp and the FBX SDK read it): of a node's per-frame values the frames
 * each of its three curves keeps as keys, so that every frame is rebuilt within a tolerance.
 * Each curve keeps its own keys (a component that moves slowly or not at all needs fewer than
 * the one that moves most), the first and last frame always, so the curves span the clip.
 * Deterministic: a greedy scan per curve that extends each segment while it still fits,
 * then keys added where the curves together do not rebuild a frame.
 */

/** Key frames for each of the three curves of a node, each sorted and starting at 0. */
using CurveKeyFrames = std::array<std::vector<int>, 3>;

/**
 * Keys for XYZ Euler angles in degrees (FBX's eEulerXYZ, R = Rz·Ry·Rx), kept continuous:
 * exact are the frames' own angles, written the values the file holds for them (exact
 * rounded, see quantized(); the same as exact when not given). Importers evaluate every
 * curve at the union of the node's key times, so what is checked, at every frame that is
 * not a key of all three curves, is what each of them rebuilds: each angle interpolated
 * linearly within toleranceDegrees of the exact one, and the rotation of the three (the
 * FBX SDK evaluating the curves, and the values Blender and Assimp take at the union's
 * times) within toleranceDegrees of the exact rotation; between two times of the union, the
 * rotation slerped (Assimp, MocapCut's reader) and the one of the normalised linear
 * quaternion (Blender's F-curves) within toleranceDegrees too. Where a frame fails, the
 * curve furthest from its exact angle there gets a key, until no frame fails. A curve whose
 * written value is the same at every frame keeps only the first and last.
 */
CurveKeyFrames rotationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double toleranceDegrees,
                                         const std::vector<Eigen::Vector3f> *written = nullptr);

/**
 * Keys for translations, each curve its own: importers interpolate translations linearly
 * per component, at any set of times, so each curve only has to hold its own frames within
 * tolerance.
 */
CurveKeyFrames translationKeyFramesPerCurve(const std::vector<Eigen::Vector3f> &exact, double tolerance,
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
