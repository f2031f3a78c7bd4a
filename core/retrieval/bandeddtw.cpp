// SPDX-License-Identifier: GPL-3.0-or-later
#include "bandeddtw.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mocapcut {

DtwBand DtwBand::make(int n, int m, double fraction, int minRadius)
{
    DtwBand band;
    band.n = n;
    band.m = m;
    int r = static_cast<int>(std::ceil(fraction * std::max(n, m)));
    // The diagonal advances (m-1)/(n-1) columns per row; a radius of at least that
    // keeps the column ranges of neighbouring rows overlapping.
    if (n > 1)
        r = std::max(r, static_cast<int>(std::ceil(double(m - 1) / double(n - 1))));
    band.radius = std::max({r, minRadius, 0});
    return band;
}

void DtwBand::rowRange(int i, int &lo, int &hi) const
{
    if (n <= 1) {
        lo = 0;
        hi = m - 1;
        return;
    }
    // Integer arithmetic: centre = i*(m-1)/(n-1), rounded consistently for every caller.
    const long long num = static_cast<long long>(i) * (m - 1);
    const long long den = n - 1;
    const long long floorC = num / den;
    const long long ceilC = (num + den - 1) / den;
    lo = static_cast<int>(std::max<long long>(0, ceilC - radius));
    hi = static_cast<int>(std::min<long long>(m - 1, floorC + radius));
}

void BandedDtw::reserve(int maxLength)
{
    if (maxLength <= 0)
        return;
    const size_t length = static_cast<size_t>(maxLength);
    if (mPrev.size() < length) {
        mPrev.resize(length);
        mCur.resize(length);
    }
}

float BandedDtw::cost(const float *a, const float *b, int dims, const DtwBand &band, float abandonAbove)
{
    const int n = band.n;
    const int m = band.m;
    if (n <= 0 || m <= 0)
        return kInfinity;
    reserve(m);
    float *prev = mPrev.data();
    float *cur = mCur.data();
    int prevLo = 0, prevHi = -1;
    const std::ptrdiff_t stride = dims; // values between consecutive samples
    for (int i = 0; i < n; ++i) {
        int lo, hi;
        band.rowRange(i, lo, hi);
        const float *ai = a + i * stride;
        float rowMin = kInfinity;
        for (int j = lo; j <= hi; ++j) {
            float best;
            if (i == 0 && j == 0) {
                best = 0.0f;
            } else {
                best = kInfinity;
                if (j > lo)
                    best = cur[j - 1];
                if (i > 0) {
                    if (j >= prevLo && j <= prevHi)
                        best = std::min(best, prev[j]);
                    if (j - 1 >= prevLo && j - 1 <= prevHi)
                        best = std::min(best, prev[j - 1]);
                }
            }
            const float c = best + squaredDistance(ai, b + j * stride, dims);
            cur[j] = c;
            rowMin = std::min(rowMin, c);
        }
        if (rowMin > abandonAbove)
            return kInfinity;
        std::swap(prev, cur);
        prevLo = lo;
        prevHi = hi;
    }
    const float result = prev[m - 1];
    return result > abandonAbove ? kInfinity : result;
}

} // namespace mocapcut
