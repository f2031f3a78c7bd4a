// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "detector.h"

#include <vector>

namespace mocapcut {

/**
 * Settings of the kernel change-point detector; all times in seconds so 30 and
 * 120 fps takes behave alike. The defaults and why (docs/EVALUATION.md has the
 * measurements):
 * - analysisRateHz 10: actions last seconds and the protocol's tolerance is 0.5 s,
 *   so 0.1 s resolution loses nothing; each sample is the mean of its frames
 *   (a box anti-alias filter), and the quadratic cost below stays small.
 * - velocitySeconds 0.3: each sample is the 8 bone angles plus 0.3 s x their
 *   angular speed |d theta / dt|, i.e. "where the limbs are" and "how far they move
 *   in the next 0.3 s" weigh alike. Exercise cycles run at 0.5-2 Hz; for a 0.5 Hz cycle
 *   the speed term is up to 2 pi 0.5 0.3 = 0.94 x the pose term, so standing still and
 *   moving slowly through the same poses are different.
 * - signedVelocity false: the speed, not the signed velocity. In a repeated action
 *   the signed velocity swings around zero every cycle, so two actions through
 *   similar poses at different speeds (13_29: twist, arms at 23-25 deg/s, then arm
 *   circles, 83-106 deg/s) differ only in the spread of that term, which a wide
 *   Gaussian kernel barely sees; their speeds differ in the mean, which it sees
 *   first. Measured by leave-one-take-out cross-validation over the 512-setting grid
 *   (docs/EVALUATION.md): F1 0.80 with the signed velocity, 0.85 with the speed.
 * - windowSeconds 2.5: a sample is represented by the kernel mean embedding of the
 *   2.5 s around it (Gaussian kernel, bandwidth by the median heuristic of the take,
 *   i.e. normalised per take). 2.5 s covers a full cycle of the slowest repeated
 *   actions (>= 0.4 Hz: squats, slow twists), so within one action the embedding
 *   hardly depends on the phase of the cycle and a segment is close to stationary.
 * - minSegmentSeconds 1.5: no clip shorter than one slow cycle.
 * - penaltySeconds 0.35: the cut list minimises sum over clips of
 *   (seconds x spread of the clip's embeddings) + penalty x cuts. A cut between two
 *   clips of a and b seconds pays for itself when ab/(a+b) x MMD^2 > 0.35 s; for two
 *   3 s clips that is MMD^2 > 0.23 (the kernel's MMD^2 lies in [0, 2]): clearly
 *   different pose distributions, not the drift within one exercise. 0.35 s is a round
 *   value inside the range (0.30-0.46 s) over which the public annotated takes score the same.
 */
struct ChangePointSettings {
    double analysisRateHz = 10.0;
    double velocitySeconds = 0.3;
    bool signedVelocity = false; ///< false: angular speed |d theta / dt| (see above); true: signed velocity
    double windowSeconds = 2.5;
    double minSegmentSeconds = 1.5;
    double penaltySeconds = 0.35;
    /**
     * Number of octave-spaced embedding windows centred (geometrically) on windowSeconds:
     * 1 = windowSeconds only; 3 = windowSeconds / 2, x 1 and x 2, averaged (kernel of the
     * concatenated embeddings). Costs one more m x m buffer and box filter per scale.
     */
    int windowScales = 1;
    /**
     * Analysis window in samples (the m x m kernel stays <= 16 MB). A longer take keeps the
     * full analysis rate: it is segmented in windows of maxSamples samples that overlap by
     * windowOverlapSamples, each with the take's one kernel bandwidth (the median over
     * maxSamples samples spread evenly over the take), and each window keeps the cuts of its
     * middle (the first from the start, the last to the end). A take of at most maxSamples
     * samples is segmented in one piece, exactly as before.
     */
    int maxSamples = 2048;
    /** Overlap of the windows of a long take: 512 samples = 51 s at 10 Hz, longer than any clip. */
    int windowOverlapSamples = 512;
};

/**
 * Segmentation of the 8-D bone-angle signal by kernel change-point detection with a
 * penalty (Harchaoui & Cappe 2007; Arlot, Celisse & Harchaoui 2019), on windowed
 * kernel mean embeddings so that periodic actions look stationary. The optimal cut
 * list for the penalised cost is found exactly by dynamic programming (O(n^2) in the
 * number of 0.1 s samples, O(n^2) memory, n <= maxSamples; longer takes in overlapping
 * windows of maxSamples samples, so linear in the take length). Leading reference frames
 * (the cgspeed T-pose) are left out.
 *
 * DetectionParams: param (0..1, default 0.5) scales the penalty,
 * penalty = penaltySeconds x 16^(0.5 - param), so higher param = more cuts like the
 * swing rule's param; minGapSeconds > 0 overrides minSegmentSeconds; cutoffHz only
 * filters Q for the chart (DetectionOutput::filtered).
 *
 * Each candidate has kind Score, score = MMD^2 between the clips before and after
 * it, ratio = the cost the cut saves / the penalty (>= 1 for every kept cut),
 * param = the penalty in seconds.
 */
class ChangePointDetector : public Detector {
public:
    static constexpr char kId[] = "changepoint";
    QString id() const override;
    QString displayName() const override;
    DetectionOutput detect(const FeatureSignal &features, const DetectionParams &params) const override;
    double minimumClipSeconds() const override;
    QString describeCandidate(const Candidate &c, double frameTime) const override;
    double confidence(const Candidate &c) const override;

    /** Settings a detection run uses for these parameters. */
    static ChangePointSettings settingsFor(const DetectionParams &params);
    /** Candidates for explicit settings (tests, experiments); frames are MOTION rows. */
    static CandidateList detectCuts(const FeatureSignal &features, const ChangePointSettings &settings);
    /**
     * detectCuts() at each of several penalties (seconds; settings.penaltySeconds is ignored):
     * the kernel and the embeddings are built once, only the segmentation runs per penalty.
     */
    static std::vector<CandidateList> detectCutsAtPenalties(const FeatureSignal &features, const ChangePointSettings &settings,
                                                            const std::vector<double> &penalties);
};

} // namespace mocapcut
