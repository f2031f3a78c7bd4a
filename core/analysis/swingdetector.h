// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "detector.h"
#include "extrema.h"

#include <vector>

namespace mocapcut {

/**
 * The paper's candidate rule (Xiao et al. 2008, the last step of its section 2; docs/EVALUATION.md, "swing") on the
 * extrema of a filtered signal (from findExtrema(), so they alternate). At each extremum swingLeft/Right =
 * |value - value of the nearest opposite extremum| on that side; it is a
 * candidate when min(swingLeft, swingRight) <= param * max(swingLeft, swingRight)
 * (and the larger swing is not zero).
 *
 * Ends: the first and last extremum have an opposite extremum on one side only,
 * and a take starts and ends mid-cycle, so the first/last sample is no fair
 * stand-in for the missing neighbour (it would propose a cut at nearly every
 * take's first and last extremum). They are therefore never candidates; a cut
 * there would cut off a fragment of less than one motion cycle anyway. They still
 * serve as the neighbours of the second and the second-to-last extremum.
 * Candidate frames are index + frameOffset.
 */
void applySwingRule(const std::vector<Extremum> &extrema, double param, int frameOffset, CandidateList &out);

/**
 * The paper's detector: low-pass (DetectionParams::cutoffHz) the Q signal, find
 * its extrema, apply the swing rule with DetectionParams::param. Leading
 * reference frames (the cgspeed T-pose, see leadingReferenceFrames()) are left out
 * of the signal before filtering; their filtered value is set to that of the first
 * real frame so charts stay continuous. minGapSeconds is not used.
 */
class SwingDetector : public Detector {
public:
    static constexpr char kId[] = "swing";
    QString id() const override;
    QString displayName() const override;
    DetectionOutput detect(const FeatureSignal &features, const DetectionParams &params) const override;
    QString paramLabel() const override;
    QString paramToolTip() const override;

    /**
     * Same, reusing out's buffers (no allocation when rerun on a signal of the same
     * length). extremaScratch keeps the extrema between runs.
     */
    void detectInto(const FeatureSignal &features, const DetectionParams &params, DetectionOutput &out,
                    std::vector<Extremum> &extremaScratch) const;
};

} // namespace mocapcut
