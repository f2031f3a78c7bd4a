// SPDX-License-Identifier: GPL-3.0-or-later
#include "detectorsupport.h"

#include "featureextractor.h"
#include "lowpassfilter.h"

#include <algorithm>

namespace mocapcut::detectorsupport {

int angleFrameCount(const FeatureSignal &features)
{
    return std::max(0, std::min<int>(features.frameCount, static_cast<int>(features.angles.size() / kLimbBoneCount)));
}

DetectionOutput chartOutput(const FeatureSignal &features, double cutoffHz)
{
    DetectionOutput out;
    const int n = std::min<int>(features.frameCount, static_cast<int>(features.q.size()));
    if (n <= 0)
        return out;
    const int skip = std::min(leadingReferenceFrames(features), n - 1);
    LowPassFilter::apply(features.q.data() + skip, n - skip, features.frameTime, cutoffHz, out.filtered);
    if (skip > 0 && !out.filtered.empty())
        out.filtered.insert(out.filtered.begin(), static_cast<size_t>(skip), out.filtered.front());
    return out;
}

AngleVector angleVector(const FeatureSignal &features, int frame)
{
    AngleVector x;
    for (int k = 0; k < kLimbBoneCount; ++k)
        x[k] = features.angle(frame, k);
    return x;
}

int axesHolding(const AngleVector &descending, double total, double energy)
{
    int r = 1;
    double kept = descending[0];
    while (r < kLimbBoneCount - 1 && kept / total < energy)
        kept += descending[r++];
    return r;
}

void AngleMoments::addFrames(const FeatureSignal &features, int first, int last)
{
    for (int f = first; f < last; ++f)
        add(angleVector(features, f));
}

AngleMatrix AngleMoments::covariance() const
{
    const AngleVector m = mean();
    const AngleMatrix cov = sq / count - m * m.transpose();
    return 0.5 * (cov + cov.transpose());
}

} // namespace mocapcut::detectorsupport
