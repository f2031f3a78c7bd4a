// SPDX-License-Identifier: GPL-3.0-or-later
#include "seriesreducer.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

void SeriesReducer::setValues(std::vector<float> values)
{
    mValues = std::move(values);
    mMin.clear();
    mMax.clear();
    const size_t blocks = mValues.size() / kBaseBlock;
    if (blocks == 0)
        return;
    std::vector<int> mins;
    std::vector<int> maxs;
    mins.reserve(blocks);
    maxs.reserve(blocks);
    for (int blockStart = 0; mins.size() < blocks; blockStart += kBaseBlock) {
        int lo = blockStart;
        int hi = lo;
        for (int i = blockStart + 1; i < blockStart + kBaseBlock; ++i) {
            if (lessThan(i, lo))
                lo = i;
            if (greaterThan(i, hi))
                hi = i;
        }
        mins.push_back(lo);
        maxs.push_back(hi);
    }
    mMin.push_back(std::move(mins));
    mMax.push_back(std::move(maxs));
    while (mMin.back().size() >= 2) {
        const std::vector<int> &pm = mMin.back();
        const std::vector<int> &px = mMax.back();
        const size_t n = pm.size() / 2;
        std::vector<int> m(n);
        std::vector<int> x(n);
        for (size_t j = 0; j < n; ++j) {
            m[j] = lessThan(pm[2 * j + 1], pm[2 * j]) ? pm[2 * j + 1] : pm[2 * j];
            x[j] = greaterThan(px[2 * j + 1], px[2 * j]) ? px[2 * j + 1] : px[2 * j];
        }
        mMin.push_back(std::move(m));
        mMax.push_back(std::move(x));
    }
}

void SeriesReducer::rangeMinMax(int begin, int end, int &minIndex, int &maxIndex) const
{
    minIndex = maxIndex = begin;
    auto consider = [&](int lo, int hi) {
        if (lessThan(lo, minIndex))
            minIndex = lo;
        if (greaterThan(hi, maxIndex))
            maxIndex = hi;
    };
    const int alignedBegin = std::min(end, (begin + kBaseBlock - 1) / kBaseBlock * kBaseBlock);
    const int alignedEnd = std::max(alignedBegin, end / kBaseBlock * kBaseBlock);
    for (int i = begin; i < alignedBegin; ++i)
        consider(i, i);
    for (int i = alignedEnd; i < end; ++i)
        consider(i, i);
    // Greedy decomposition of the aligned middle into the largest aligned blocks.
    int b = alignedBegin / kBaseBlock;
    const int e = alignedEnd / kBaseBlock;
    while (b < e) {
        size_t k = 0; // the level: blocks of kBaseBlock << k samples
        while (k + 1 < mMin.size() && (b & ((2 << k) - 1)) == 0 && b + (2 << k) <= e)
            ++k;
        const size_t j = static_cast<size_t>(b >> k);
        consider(mMin[k][j], mMax[k][j]);
        b += 1 << k;
    }
}

SeriesReducer::Layout SeriesReducer::layout(double first, double last, int pixels) const
{
    Layout l;
    if (mValues.empty() || !(last >= first))
        return l;
    const int n = size();
    l.first = std::clamp(static_cast<int>(std::floor(first)), 0, n - 1);
    l.last = std::clamp(static_cast<int>(std::ceil(last)), 0, n - 1);
    const int count = l.last - l.first + 1;
    pixels = std::max(pixels, 3);
    if (count <= 2 * pixels)
        return l;
    l.raw = false;
    // With this width at most pixels - 1 aligned buckets touch [first, last], which
    // leaves room for the two end samples within 2 * pixels points.
    l.bucketWidth = (count + pixels - 3) / (pixels - 2);
    return l;
}

template <typename MinMax>
void SeriesReducer::reduceWith(double first, double last, int pixels, QList<QPointF> &out,
                               MinMax minMax) const
{
    out.clear();
    const Layout l = layout(first, last, pixels);
    if (l.last < l.first)
        return;
    const float *value = mValues.data(); // value[i]: frame i's, for the int frames of the layout
    if (l.raw) {
        out.reserve(l.last - l.first + 1);
        for (int i = l.first; i <= l.last; ++i)
            out.append(QPointF(i, value[i]));
        return;
    }
    const int w = l.bucketWidth;
    out.reserve(2 * ((l.last / w) - (l.first / w) + 2));
    // The end samples keep the line reaching the plot edges while panning.
    out.append(QPointF(l.first, value[l.first]));
    for (int bucket = l.first / w; bucket <= l.last / w; ++bucket) {
        const int begin = std::max(l.first, bucket * w);
        const int end = std::min(l.last + 1, (bucket + 1) * w);
        int lo = begin;
        int hi = begin;
        minMax(begin, end, lo, hi);
        const int a = std::min(lo, hi);
        const int b = std::max(lo, hi);
        if (a != l.first)
            out.append(QPointF(a, value[a]));
        if (b != a)
            out.append(QPointF(b, value[b]));
    }
    if (out.last().x() != l.last)
        out.append(QPointF(l.last, value[l.last]));
}

void SeriesReducer::reduce(double first, double last, int pixels, QList<QPointF> &out) const
{
    reduceWith(first, last, pixels, out,
               [this](int b, int e, int &lo, int &hi) { rangeMinMax(b, e, lo, hi); });
}

QList<QPointF> SeriesReducer::reduce(double first, double last, int pixels) const
{
    QList<QPointF> out;
    reduce(first, last, pixels, out);
    return out;
}

QList<QPointF> SeriesReducer::reduceBruteForce(double first, double last, int pixels) const
{
    QList<QPointF> out;
    reduceWith(first, last, pixels, out, [this](int b, int e, int &lo, int &hi) {
        lo = hi = b;
        for (int i = b + 1; i < e; ++i) {
            if (lessThan(i, lo))
                lo = i;
            if (greaterThan(i, hi))
                hi = i;
        }
    });
    return out;
}

} // namespace mocapcut
