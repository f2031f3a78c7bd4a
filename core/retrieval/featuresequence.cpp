// SPDX-License-Identifier: GPL-3.0-or-later
#include "featuresequence.h"

#include "analysis/featureextractor.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

int FeatureSequence::lastFrameOfSample(int s) const
{
    return std::min(frameCount - 1, firstFrame + (s + 1) * step - 1);
}

int FeatureSequence::sampleOfFrame(int frame) const
{
    if (length <= 0)
        return 0;
    return std::clamp((frame - firstFrame) / std::max(1, step), 0, length - 1);
}

int SequencePreparer::stepFor(double frameTime) const
{
    if (frameTime <= 0 || mOptions.sampleRate <= 0)
        return 1;
    return std::max(1, static_cast<int>(std::lround(1.0 / (frameTime * mOptions.sampleRate))));
}

FeatureSequence SequencePreparer::downsample(const FeatureSignal &features) const
{
    FeatureSequence out;
    out.dims = kLimbBoneCount;
    out.step = stepFor(features.frameTime);
    out.frameCount = features.frameCount;
    out.firstFrame = features.frameCount > 1 ? leadingReferenceFrames(features) : 0;
    const int usable = features.frameCount - out.firstFrame;
    // A trailing partial block still counts when it is at least half a block.
    out.length = usable <= 0 ? 0 : (usable + out.step / 2) / out.step;
    if (out.length == 0 && usable > 0)
        out.length = 1;
    out.values.assign(static_cast<size_t>(out.length) * kLimbBoneCount, 0.0f);
    float *dst = out.values.data();
    for (int s = 0; s < out.length; ++s, dst += kLimbBoneCount) {
        const int f0 = out.firstFrame + s * out.step;
        const int f1 = std::min(features.frameCount, f0 + out.step);
        for (int f = f0; f < f1; ++f)
            for (int d = 0; d < kLimbBoneCount; ++d)
                dst[d] += features.angle(f, d);
        const float inv = 1.0f / static_cast<float>(std::max(1, f1 - f0));
        for (int d = 0; d < kLimbBoneCount; ++d)
            dst[d] *= inv;
    }
    return out;
}

SequenceSums SequenceSums::of(const FeatureSequence &seq)
{
    SequenceSums out;
    for (int s = 0; s < seq.length; ++s) {
        const float *x = seq.sample(s);
        for (size_t d = 0; d < kLimbBoneCount; ++d) {
            out.sum[d] += x[d];
            out.sum2[d] += double(x[d]) * x[d];
        }
        out.count += 1;
        if (s > 0) {
            const float *p = seq.sample(s - 1);
            for (size_t d = 0; d < kLimbBoneCount; ++d)
                out.vsum2[d] += double(x[d] - p[d]) * (x[d] - p[d]);
            out.vcount += 1;
        }
    }
    return out;
}

void SequenceSums::add(const SequenceSums &o)
{
    for (size_t d = 0; d < kLimbBoneCount; ++d) {
        sum[d] += o.sum[d];
        sum2[d] += o.sum2[d];
        vsum2[d] += o.vsum2[d];
    }
    count += o.count;
    vcount += o.vcount;
}

FeatureStats SequencePreparer::statistics(const std::vector<const FeatureSequence *> &raw)
{
    std::vector<SequenceSums> perTake;
    perTake.reserve(raw.size());
    for (const FeatureSequence *seq : raw)
        perTake.push_back(SequenceSums::of(*seq));
    return statistics(perTake);
}

FeatureStats SequencePreparer::statistics(const std::vector<SequenceSums> &perTake)
{
    SequenceSums all;
    for (const SequenceSums &t : perTake)
        all.add(t);
    FeatureStats stats;
    for (size_t d = 0; d < kLimbBoneCount; ++d) {
        const double mean = all.count > 0 ? all.sum[d] / all.count : 0.0;
        const double var = all.count > 0 ? std::max(0.0, all.sum2[d] / all.count - mean * mean) : 0.0;
        const double vvar = all.vcount > 0 ? all.vsum2[d] / all.vcount : 0.0;
        // A dimension that never moves must not blow up into noise: floor the deviation.
        stats.mean[d] = static_cast<float>(mean);
        stats.scale[d] = static_cast<float>(1.0 / std::max(std::sqrt(var), 0.05));
        stats.velScale[d] = static_cast<float>(1.0 / std::max(std::sqrt(vvar), 0.01));
    }
    return stats;
}

FeatureSequence SequencePreparer::normalise(const FeatureSequence &raw, const FeatureStats &stats) const
{
    FeatureSequence out;
    normaliseInto(raw, stats, out);
    return out;
}

void SequencePreparer::normaliseInto(const FeatureSequence &raw, const FeatureStats &stats, FeatureSequence &out) const
{
    // Field by field into out's own buffer: a copy of raw's values only to replace them
    // would cost a page fault per 4 KB for nothing.
    out.length = raw.length;
    out.firstFrame = raw.firstFrame;
    out.step = raw.step;
    out.frameCount = raw.frameCount;
    out.dims = normalisedDims();
    out.values.resize(static_cast<size_t>(out.length) * static_cast<size_t>(out.dims));
    float *dst = out.values.data();
    for (int s = 0; s < raw.length; ++s, dst += out.dims) {
        const float *x = raw.sample(s);
        for (size_t d = 0; d < kLimbBoneCount; ++d)
            dst[d] = (x[d] - stats.mean[d]) * stats.scale[d];
        if (!mOptions.velocity)
            continue;
        // Central difference (one-sided at the ends), in units of one sample step.
        const float *prev = raw.sample(std::max(0, s - 1));
        const float *next = raw.sample(std::min(raw.length - 1, s + 1));
        const int span = std::min(raw.length - 1, s + 1) - std::max(0, s - 1);
        const float inv = span > 0 ? 1.0f / static_cast<float>(span) : 0.0f;
        for (size_t d = 0; d < kLimbBoneCount; ++d)
            dst[kLimbBoneCount + d] = (next[d] - prev[d]) * inv * stats.velScale[d] * mOptions.velocityWeight;
    }
}

} // namespace mocapcut
