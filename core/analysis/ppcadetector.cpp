// SPDX-License-Identifier: GPL-3.0-or-later
#include "ppcadetector.h"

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
constexpr double kMinRise = 1.0;
using Vec = detectorsupport::AngleVector;
using Mat = detectorsupport::AngleMatrix;
using detectorsupport::AngleMoments;
using detectorsupport::angleVector;

/**
 * Inverse of the PPCA covariance fitted to `model`: U_r diag(1/lambda) U_r^T +
 * (I - U_r U_r^T) / sigma^2, r axes holding `energy` of the variance.
 */
Mat ppcaInverse(const AngleMoments &model, double energy, Vec *mean)
{
    *mean = model.mean();
    Eigen::SelfAdjointEigenSolver<Mat> es(model.covariance());
    Vec lambda = es.eigenvalues().reverse(); // descending
    Mat u = es.eigenvectors().rowwise().reverse();
    const double total = std::max(lambda.sum(), 1e-12);
    // Angles are float32 radians: variance below 1e-8 rad^2 (0.006 degree std) is rounding, not motion.
    const double floor = std::max(1e-9 * total, 1e-8);
    for (int k = 0; k < kD; ++k)
        lambda[k] = std::max(lambda[k], floor);
    const int r = detectorsupport::axesHolding(lambda, total, energy);
    double sigma2 = 0.0;
    for (int k = r; k < kD; ++k)
        sigma2 += lambda[k];
    sigma2 = std::max(sigma2 / (kD - r), floor);
    Mat inv = Mat::Identity() / sigma2;
    for (int k = 0; k < r; ++k)
        inv.noalias() += (1.0 / lambda[k] - 1.0 / sigma2) * u.col(k) * u.col(k).transpose();
    return inv;
}

} // namespace

QString PpcaDetector::id() const
{
    return QLatin1String(kId);
}

QString PpcaDetector::displayName() const
{
    return QCoreApplication::translate("Detector", "PPCA (Barbi\u010d et al. 2004)");
}

QString PpcaDetector::describeCandidate(const Candidate &c, double frameTime) const
{
    if (c.kind != Candidate::Kind::Score)
        return Detector::describeCandidate(c, frameTime);
    return QCoreApplication::translate("Detector", "PPCA at %1 s: the next frames fit the model of the clip so far badly; Mahalanobis distance rose %2 over its valley (%3\u00d7 the required rise)")
        .arg(c.frame * frameTime, 0, 'f', 2)
        .arg(c.score, 0, 'g', 3)
        .arg(c.ratio, 0, 'f', 2);
}

double PpcaDetector::confidence(const Candidate &c) const
{
    // ratio: the rise over the valley, in required rises.
    return c.kind == Candidate::Kind::Score ? marginOver(c.ratio) : Detector::confidence(c);
}

PpcaSettings PpcaDetector::settingsFor(const DetectionParams &params)
{
    PpcaSettings s;
    s.riseFraction = 0.2 * (1.0 - std::clamp(params.param, 0.0, 1.0));
    return s;
}

CandidateList PpcaDetector::detectCuts(const FeatureSignal &features, const PpcaSettings &settings)
{
    CandidateList out;
    const int n = detectorsupport::angleFrameCount(features);
    if (n < 2 || !(features.frameTime > 0))
        return out;
    const int skip = std::min(leadingReferenceFrames(features), n - 1);
    const int window = std::max(2, static_cast<int>(std::lround(settings.windowSeconds / features.frameTime)));
    const int delta = std::max(1, static_cast<int>(std::lround(settings.stepSeconds / features.frameTime)));

    std::vector<double> h;
    std::vector<int> ks;
    int start = skip;
    while (start + 2 * window <= n) {
        // One pass: H(K) for K = start + T, start + T + Delta, ... while K + T <= n.
        h.clear();
        ks.clear();
        AngleMoments model, next;
        model.addFrames(features, start, start + window);
        int k = start + window;
        next.addFrames(features, k, k + window);
        while (true) {
            Vec mean;
            const Mat inv = ppcaInverse(model, settings.energy, &mean);
            // Mean Mahalanobis distance of [k, k+T): trace(C^-1 * scatter about the model mean).
            const Vec mu = next.mean();
            const Mat scatter = next.sq / next.count - mean * mu.transpose() - mu * mean.transpose() + mean * mean.transpose();
            h.push_back((inv.cwiseProduct(scatter)).sum());
            ks.push_back(k);
            if (k + delta + window > n)
                break;
            for (int f = k; f < k + delta; ++f) {
                const Vec x = angleVector(features, f);
                model.add(x);
                next.remove(x);
            }
            next.addFrames(features, k + window, k + window + delta);
            k += delta;
        }
        if (h.size() < 3)
            break;
        const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
        const double rise = settings.riseFraction * (*hi - *lo);
        double valley = h[0];
        int found = -1;
        for (size_t i = 1; i + 1 < h.size(); ++i) {
            valley = std::min(valley, h[i]);
            // A model explains its own data at a mean squared Mahalanobis distance of about d = 8;
            // a rise below kMinRise is noise even when the pass has no larger peak.
            if (h[i] >= h[i - 1] && h[i] > h[i + 1] && h[i] - valley >= std::max(rise, kMinRise)) {
                found = static_cast<int>(i);
                break;
            }
        }
        if (found < 0)
            break;
        const size_t peak = static_cast<size_t>(found);
        Candidate c;
        c.frame = ks[peak];
        c.kind = Candidate::Kind::Score;
        c.score = static_cast<float>(h[peak] - valley);
        c.ratio = static_cast<float>(rise > 0 ? c.score / rise : 0.0);
        c.param = static_cast<float>(rise);
        c.detector = QLatin1String(kId);
        out.push_back(c);
        start = c.frame;
    }
    return out;
}

DetectionOutput PpcaDetector::detect(const FeatureSignal &features, const DetectionParams &params) const
{
    DetectionOutput out = detectorsupport::chartOutput(features, params.cutoffHz);
    if (!out.filtered.empty())
        out.candidates = detectCuts(features, settingsFor(params));
    return out;
}

} // namespace mocapcut
