// SPDX-License-Identifier: GPL-3.0-or-later
#include "swingdetector.h"

#include "featureextractor.h"
#include "lowpassfilter.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace mocapcut {

void applySwingRule(const std::vector<Extremum> &extrema, double param, int frameOffset, CandidateList &out)
{
    out.clear();
    const size_t m = extrema.size();
    for (size_t k = 1; k + 1 < m; ++k) {
        const Extremum &e = extrema[k];
        const float left = extrema[k - 1].value;
        const float right = extrema[k + 1].value;
        const float swingLeft = std::abs(e.value - left);
        const float swingRight = std::abs(e.value - right);
        const float lo = std::min(swingLeft, swingRight);
        const float hi = std::max(swingLeft, swingRight);
        if (!(hi > 0.0f) || lo > static_cast<float>(param) * hi)
            continue;
        Candidate c;
        c.frame = e.index + frameOffset;
        c.kind = e.isMaximum ? Candidate::Kind::Maximum : Candidate::Kind::Minimum;
        c.swingLeft = swingLeft;
        c.swingRight = swingRight;
        c.ratio = lo / hi;
        c.param = static_cast<float>(param);
        c.detector = QLatin1String(SwingDetector::kId);
        out.push_back(c);
    }
}

QString SwingDetector::id() const
{
    return QLatin1String(kId);
}

QString SwingDetector::displayName() const
{
    return QCoreApplication::translate("Detector", "Swing ratio (Xiao et al. 2008)");
}

QString SwingDetector::paramLabel() const
{
    return QCoreApplication::translate("Detector", "&Jump");
}

QString SwingDetector::paramToolTip() const
{
    return QCoreApplication::translate("Detector", "The paper's jump parameter: an extremum becomes a candidate when its smaller "
                                                   "swing is at most this fraction of the larger one (0.5 works best)");
}

void SwingDetector::detectInto(const FeatureSignal &features, const DetectionParams &params,
                               DetectionOutput &out, std::vector<Extremum> &extremaScratch) const
{
    const int n = std::min<int>(features.frameCount, static_cast<int>(features.q.size()));
    if (n <= 0) {
        out.filtered.clear();
        out.candidates.clear();
        return;
    }
    const int skip = std::min(leadingReferenceFrames(features), n - 1);
    const double param = std::clamp(params.param, 0.0, 1.0);
    LowPassFilter::apply(features.q.data() + skip, n - skip, features.frameTime, params.cutoffHz, out.filtered);
    if (skip > 0) {
        // Put the skipped frames in front (filtered holds n - skip samples).
        const float firstReal = out.filtered.front();
        out.filtered.insert(out.filtered.begin(), static_cast<size_t>(skip), firstReal);
    }
    const float *signal = out.filtered.data() + skip;
    findExtrema(signal, n - skip, extremaScratch);
    applySwingRule(extremaScratch, param, skip, out.candidates);
}

DetectionOutput SwingDetector::detect(const FeatureSignal &features, const DetectionParams &params) const
{
    DetectionOutput out;
    std::vector<Extremum> extrema;
    detectInto(features, params, out, extrema);
    return out;
}

} // namespace mocapcut
