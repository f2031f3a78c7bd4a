// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mocapcut {

/**
 * The MOTION block of a take: frameCount rows of channelCount float32 values,
 * stored contiguously row after row (row i starts at data() + i * channelCount).
 * Angles are in degrees, positions in the file's units. Frame indices are the
 * 0-based MOTION rows everywhere in MocapCut.
 */
class Motion {
public:
    Motion() = default;
    Motion(int frameCount, int channelCount, double frameTime)
        : mFrameCount(frameCount), mChannelCount(channelCount), mFrameTime(frameTime),
          mData(static_cast<size_t>(frameCount) * static_cast<size_t>(channelCount), 0.0f) {}

    int frameCount() const { return mFrameCount; }
    int channelCount() const { return mChannelCount; }
    /** Seconds per frame (BVH "Frame Time"). */
    double frameTime() const { return mFrameTime; }
    double fps() const { return mFrameTime > 0 ? 1.0 / mFrameTime : 0.0; }
    double durationSeconds() const { return mFrameCount * mFrameTime; }
    void setFrameTime(double t) { mFrameTime = t; }

    const float *row(int frame) const { return mData.data() + static_cast<size_t>(frame) * static_cast<size_t>(mChannelCount); }
    float *row(int frame) { return mData.data() + static_cast<size_t>(frame) * static_cast<size_t>(mChannelCount); }
    float value(int frame, int channel) const { return row(frame)[channel]; }

    const std::vector<float> &data() const { return mData; }
    std::vector<float> &data() { return mData; }
    /** Adopts rows already filled by a reader; data.size() must be frames * channels. */
    void assign(std::vector<float> data, int frameCount, int channelCount, double frameTime)
    {
        mData = std::move(data);
        mFrameCount = frameCount;
        mChannelCount = channelCount;
        mFrameTime = frameTime;
    }
    /** Rows [first, last] inclusive as a new Motion (for clip export). */
    Motion slice(int first, int last) const
    {
        Motion m(last - first + 1, mChannelCount, mFrameTime);
        std::copy(row(first), row(last) + mChannelCount, m.mData.begin());
        return m;
    }

    bool operator==(const Motion &o) const
    {
        return mFrameCount == o.mFrameCount && mChannelCount == o.mChannelCount
            && mFrameTime == o.mFrameTime && mData == o.mData;
    }

private:
    int mFrameCount = 0;
    int mChannelCount = 0;
    double mFrameTime = 0.0;
    std::vector<float> mData;
};

} // namespace mocapcut
