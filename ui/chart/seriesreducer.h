// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QPointF>
#include <vector>

namespace mocapcut {

/**
 * Min/max-per-pixel reduction of a sampled signal for drawing.
 *
 * Qt Charts draws every point it is given, so a one-hour take (432,000 frames)
 * would be far too slow to pan or zoom. The reducer keeps, for each pixel
 * column of the visible frame range, the sample with the smallest and the one
 * with the largest value (in frame order), which draws exactly the same
 * envelope as the full signal. A min/max pyramid over aligned blocks makes a
 * reduction cost O(pixels · log(frames)) instead of O(visible frames).
 *
 * Points are returned as (frame, value). Bucket boundaries are aligned to
 * multiples of the bucket width in absolute frames, so panning does not make
 * the curve shimmer.
 */
class SeriesReducer {
public:
    SeriesReducer() = default;
    explicit SeriesReducer(std::vector<float> values) { setValues(std::move(values)); }

    /** Takes the samples and builds the pyramid (O(n)). */
    void setValues(std::vector<float> values);
    const std::vector<float> &values() const { return mValues; }
    int size() const { return static_cast<int>(mValues.size()); }
    bool isEmpty() const { return mValues.empty(); }

    /**
     * Reduces the frames visible in [first, last] (fractional frames allowed; the
     * samples just outside are included so the line reaches the edges) to at most
     * 2 · pixels points. When the range holds no more than 2 · pixels samples they
     * are returned unchanged.
     */
    QList<QPointF> reduce(double first, double last, int pixels) const;
    /** Same, reusing out's storage (no allocation once it has grown). */
    void reduce(double first, double last, int pixels, QList<QPointF> &out) const;

    /** Reference implementation scanning every sample; used by the tests. */
    QList<QPointF> reduceBruteForce(double first, double last, int pixels) const;

    /** Index of the min and of the max sample in [begin, end) (ties: lowest index). */
    void rangeMinMax(int begin, int end, int &minIndex, int &maxIndex) const;

    /** Samples per block of the lowest pyramid level. */
    static constexpr int kBaseBlock = 16;

private:
    struct Layout {
        int first = 0;
        int last = -1;
        int bucketWidth = 1;
        bool raw = true;
    };
    Layout layout(double first, double last, int pixels) const;
    bool lessThan(int a, int b) const
    {
        const float va = mValues[static_cast<size_t>(a)];
        const float vb = mValues[static_cast<size_t>(b)];
        return va < vb || (va == vb && a < b);
    }
    bool greaterThan(int a, int b) const
    {
        const float va = mValues[static_cast<size_t>(a)];
        const float vb = mValues[static_cast<size_t>(b)];
        return va > vb || (va == vb && a < b);
    }
    template <typename MinMax>
    void reduceWith(double first, double last, int pixels, QList<QPointF> &out, MinMax minMax) const;

    std::vector<float> mValues;
    /** mMin[k][j] / mMax[k][j]: sample index of the min / max of block j of size kBaseBlock << k. */
    std::vector<std::vector<int>> mMin;
    std::vector<std::vector<int>> mMax;
};

} // namespace mocapcut
