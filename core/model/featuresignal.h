// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bonemap.h"
#include "candidate.h"

#include <vector>

namespace mocapcut {

/**
 * The per-frame bone-angle features of a take (paper eq. 2-3). Computed once per
 * take and bone map; detection runs on it as often as parameters change.
 */
struct FeatureSignal {
    int frameCount = 0;
    double frameTime = 0.0;
    BoneMap boneMap;
    std::vector<float> angles;  ///< frameCount x 8, radians, row-major, limb bones in FeatureBone order
    std::vector<float> q;       ///< Q_i = ||theta_i||, radians

    float angle(int frame, int bone) const { return angles[static_cast<size_t>(frame) * kLimbBoneCount + static_cast<size_t>(bone)]; }
};

/** What a detector produces: the signal it looked at (for the chart) and its candidates. */
struct DetectionOutput {
    std::vector<float> filtered;  ///< filtered Q (same length as the signal)
    CandidateList candidates;     ///< sorted by frame, unique
};

} // namespace mocapcut
