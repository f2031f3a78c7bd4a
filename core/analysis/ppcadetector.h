// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "detector.h"

namespace mocapcut {

/**
 * Settings of the PPCA segmenter, the published ones of Barbic et al. 2004
 * (T = 150 frames at 120 fps, Delta = 10 frames, 95 % energy, a peak must rise
 * (max - min) / 10 over the preceding valley), converted to seconds.
 */
struct PpcaSettings {
    double windowSeconds = 1.25;      ///< T: 150 frames at 120 fps
    double stepSeconds = 10.0 / 120.0;///< Delta: 10 frames at 120 fps
    double energy = 0.95;             ///< fraction of variance kept by the r principal axes
    double riseFraction = 0.1;        ///< R = riseFraction x (max H - min H)
};

/**
 * Probabilistic-PCA segmentation after Barbic, Safonova, Pan, Faloutsos, Hodgins
 * and Pollard, "Segmenting Motion Capture Data into Distinct Behaviors",
 * Graphics Interface 2004, section 3.2.
 *
 * From the start of the current segment s, for K = s + T, s + T + Delta, ...: fit a
 * PPCA model (mean, covariance W W^T + sigma^2 I with r axes holding `energy` of the
 * variance, sigma^2 = mean of the discarded eigenvalues) to frames [s, K) and take
 * H(K) = mean Mahalanobis distance of frames [K, K + T) under it. H peaks where a new
 * behaviour begins. The first peak that rises at least R = riseFraction x (max - min
 * of this pass's H) above the preceding valley is a cut; the next pass starts there.
 *
 * Difference from the paper, said honestly: Barbic et al. model 56-D joint
 * quaternions; MocapCut's FeatureSignal holds the paper's 8 bone angles, so the PPCA
 * runs on those 8 dimensions (velocity dimensions were tried and did worse).
 * Running means and scatter matrices come from prefix sums, so each K costs one
 * 8 x 8 eigen-decomposition instead of a refit over all frames.
 *
 * DetectionParams: param (0..1, default 0.5) sets riseFraction = 0.2 x (1 - param),
 * i.e. the published 1/10 at the default; cutoffHz only filters Q for the chart.
 * Candidates have kind Score, score = the rise of the peak above its valley,
 * ratio = rise / R, param = R.
 */
class PpcaDetector : public Detector {
public:
    static constexpr char kId[] = "ppca";
    QString id() const override;
    QString displayName() const override;
    DetectionOutput detect(const FeatureSignal &features, const DetectionParams &params) const override;
    QString describeCandidate(const Candidate &c, double frameTime) const override;
    double confidence(const Candidate &c) const override;

    static PpcaSettings settingsFor(const DetectionParams &params);
    static CandidateList detectCuts(const FeatureSignal &features, const PpcaSettings &settings);
};

} // namespace mocapcut
