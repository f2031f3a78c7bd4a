// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "detector.h"

namespace mocapcut {

/**
 * Settings of the PCA-SVD segmenter, Barbic et al. 2004's first method, in seconds
 * (their frame counts at 120 fps in brackets; stepSeconds and historySeconds are ours,
 * docs/EVALUATION.md says why).
 */
struct PcaSvdSettings {
    double initialSeconds = 2.0;       ///< T [240]: the first window of a segment; it fixes r
    double lagSeconds = 0.5;           ///< l [60]: d_i = e_i - e_(i-l), the error the last l s added
    double stepSeconds = 10.0 / 120.0; ///< the step of i [10], as for PPCA's Delta
    double energy = 0.9;               ///< tau: r axes hold this fraction of the first window's variance
    double kSigma = 3.0;               ///< a cut when d_i > mean + kSigma x std of the earlier d
    double historySeconds = 1.0;       ///< mean and std of d need at least this much history first
};

/**
 * PCA-SVD segmentation after Barbic, Safonova, Pan, Faloutsos, Hodgins and Pollard,
 * "Segmenting Motion Capture Data into Distinct Behaviors", Graphics Interface 2004,
 * section 3.1: one behaviour lives in a low-dimensional linear subspace, so while
 * the frames [s, i) stay in one behaviour the projection error of their best
 * r-dimensional PCA fit, e_i = (i - s) x (sum of the discarded eigenvalues), grows at
 * a steady rate; when a new behaviour begins it grows faster. r is the smallest
 * number of axes that holds `energy` of the variance of the first T seconds of the
 * segment. The derivative d_i = e_i - e_(i - l) is compared with the mean and
 * standard deviation of all its earlier values in the segment; the first i with
 * d_i > mean + kSigma x std (once historySeconds of d exist) is a cut, and the next
 * segment starts there.
 *
 * Difference from the paper, said honestly: Barbic et al. fit 56-D joint
 * quaternions; here the PCA runs on the paper's 8 bone angles (FeatureSignal), as for
 * PpcaDetector. Running sums make each step one 8 x 8 eigen-decomposition.
 *
 * DetectionParams: param (0..1, default 0.5) sets kSigma = 6 x (1 - param), i.e. the
 * published 3 at the default (higher param = more cuts); cutoffHz only filters Q for
 * the chart. Candidates have kind Score, score = (d_i - mean) / std, ratio = score /
 * kSigma (> 1 for every cut), param = kSigma.
 */
class PcaSvdDetector : public Detector {
public:
    static constexpr char kId[] = "pcasvd";
    QString id() const override;
    QString displayName() const override;
    DetectionOutput detect(const FeatureSignal &features, const DetectionParams &params) const override;
    QString describeCandidate(const Candidate &c, double frameTime) const override;
    double confidence(const Candidate &c) const override;

    static PcaSvdSettings settingsFor(const DetectionParams &params);
    /** Candidates for explicit settings (tests, experiments); frames are MOTION rows. */
    static CandidateList detectCuts(const FeatureSignal &features, const PcaSvdSettings &settings);
};

} // namespace mocapcut
