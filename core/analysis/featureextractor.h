// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bonemap.h"
#include "model/featuresignal.h"
#include "model/loaderror.h"
#include "model/take.h"

#include <QString>

namespace mocapcut {

/**
 * Computes the paper's features (eq. 2-3) for every frame of a take:
 * theta_k = acos(clamp(B_k . B_c / |B_k||B_c|)) for the 8 limb bones against the
 * central bone, and Q = ||theta||. Forward kinematics is streamed frame by frame
 * (positions are never stored for the whole take) and only the joints the bone
 * map needs are evaluated; long takes are split over two threads (QtConcurrent).
 * A bone of zero length in a frame (only possible with position channels) gives
 * angle 0 for that frame.
 *
 * Returns false if the map is incomplete or the progress callback cancelled
 * (error then says why; empty when cancelled). progress is called on the calling
 * thread with frames done / total.
 */
bool computeFeatures(const Take &take, const BoneMap &map, FeatureSignal &out, QString *error = nullptr,
                     const ProgressCallback &progress = {});

/**
 * Number of leading frames that are a reference pose rather than motion (0 or 1).
 * cgspeed BVH files (and many others) start with a T-pose frame that jumps to the
 * real motion at frame 1; no annotator cuts there, so detectors skip it. Frame 0
 * counts as a reference frame when its pose distance to frame 1 (||theta_0 - theta_1||)
 * is at least 0.35 rad (20 degrees) and at least 4x every frame-to-frame step in
 * the following 0.5 s: real motion is continuous, a pasted-in rest pose is not.
 */
int leadingReferenceFrames(const FeatureSignal &features);

} // namespace mocapcut
