// SPDX-License-Identifier: GPL-3.0-or-later
#include "pcasvddetector.h"

#include "detectorsupport.h"
#include "featureextractor.h"

#include <QCoreApplication>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapcut {

namespace {

constexpr int kD = kLimbBoneCount;
using Vec = detectorsupport::AngleVector;
using Mat = detectorsupport::AngleMatrix;

/** Eigenvalues of the covariance of the frames in m, descending, >= 0. */
Vec eigenvalues(const detectorsupport::AngleMoments &m)
{
    Eigen::SelfAdjointEigenSolver<Mat> es(m.covariance(), Eigen::EigenvaluesOnly);
    return es.eigenvalues().reverse().cwiseMax(0.0);
}

} // namespace

QString PcaSvdDetector::id() const
{
    return QLatin1String(kId);
}

QString PcaSvdDetector::displayName() const
{
    return QCoreApplication::translate("Detector", "PCA-SVD (Barbi\u010d et al. 2004)");
}

QString PcaSvdDetector::describeCandidate(const Candidate &c, double frameTime) const
{
    if (c.kind != Candidate::Kind::Score)
        return Detector::describeCandidate(c, frameTime);
    return QCoreApplication::translate("Detector", "PCA-SVD at %1 s: the projection error of the clip's low-dimensional fit grows faster than before, %2 standard deviations above its mean rate (a cut needs %3)")
        .arg(c.frame * frameTime, 0, 'f', 2)
        .arg(c.score, 0, 'f', 1)
        .arg(c.param, 0, 'f', 1);
}

double PcaSvdDetector::confidence(const Candidate &c) const
{
    // score: standard deviations above the mean rate; param: the ones a cut needs.
    if (c.kind != Candidate::Kind::Score)
        return Detector::confidence(c);
    return c.param > 0.0f ? marginOver(double(c.score) / double(c.param)) : 0.0;
}

PcaSvdSettings PcaSvdDetector::settingsFor(const DetectionParams &params)
{
    PcaSvdSettings s;
    s.kSigma = 6.0 * (1.0 - std::clamp(params.param, 0.0, 1.0));
    return s;
}

CandidateList PcaSvdDetector::detectCuts(const FeatureSignal &features, const PcaSvdSettings &settings)
{
    CandidateList out;
    const int n = detectorsupport::angleFrameCount(features);
    if (n < 2 || !(features.frameTime > 0))
        return out;
    const int skip = std::min(leadingReferenceFrames(features), n - 1);
    const int initial = std::max(2, static_cast<int>(std::lround(settings.initialSeconds / features.frameTime)));
    const int step = std::max(1, static_cast<int>(std::lround(settings.stepSeconds / features.frameTime)));
    const int lagSteps = std::max(1, static_cast<int>(std::lround(settings.lagSeconds / (step * features.frameTime))));
    const int historySteps = std::max(2, static_cast<int>(std::lround(settings.historySeconds / (step * features.frameTime))));

    const size_t lag = static_cast<size_t>(lagSteps); // errors back to the one lagSteps earlier
    const double dFloor = 1e-8 * lagSteps * step;
    std::vector<double> errors; // e at i = s + T, s + T + step, ...
    int start = skip;
    while (start + initial + lagSteps * step <= n) {
        detectorsupport::AngleMoments m;
        m.addFrames(features, start, start + initial);
        const Vec first = eigenvalues(m);
        // A segment that does not move has no subspace to leave: stop (nothing to cut).
        if (!(first.sum() > 1e-8))
            break;
        const int r = detectorsupport::axesHolding(first, first.sum(), settings.energy);
        errors.clear();
        double dSum = 0.0, dSq = 0.0;
        int dCount = 0;
        int i = start + initial;
        int found = -1;
        double z = 0.0;
        while (true) {
            const Vec lambda = eigenvalues(m);
            double discarded = 0.0;
            for (int k = r; k < kD; ++k)
                discarded += lambda[k];
            errors.push_back(m.count * discarded);
            const size_t at = errors.size() - 1;
            if (at >= lag) {
                const double d = errors[at] - errors[at - lag];
                if (dCount >= historySteps) {
                    const double mean = dSum / dCount;
                    // Float32 angles: a residual variance below 1e-8 rad^2 per frame is rounding, not
                    // motion, so the spread of d is floored there (a still pose gives no cuts).
                    const double sd = std::max(std::sqrt(std::max(0.0, dSq / dCount - mean * mean)), dFloor);
                    if (d > mean + settings.kSigma * sd && d - mean > dFloor) {
                        found = i;
                        z = (d - mean) / sd;
                        break;
                    }
                }
                dSum += d;
                dSq += d * d;
                ++dCount;
            }
            if (i + step > n)
                break;
            m.addFrames(features, i, i + step);
            i += step;
        }
        if (found < 0)
            break;
        Candidate c;
        c.frame = found;
        c.kind = Candidate::Kind::Score;
        c.score = static_cast<float>(z);
        c.ratio = static_cast<float>(settings.kSigma > 0 ? z / settings.kSigma : 0.0);
        c.param = static_cast<float>(settings.kSigma);
        c.detector = QLatin1String(kId);
        out.push_back(c);
        start = found;
    }
    return out;
}

DetectionOutput PcaSvdDetector::detect(const FeatureSignal &features, const DetectionParams &params) const
{
    DetectionOutput out = detectorsupport::chartOutput(features, params.cutoffHz);
    if (!out.filtered.empty())
        out.candidates = detectCuts(features, settingsFor(params));
    return out;
}

} // namespace mocapcut
