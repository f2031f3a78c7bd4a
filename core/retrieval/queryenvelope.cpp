// SPDX-License-Identifier: GPL-3.0-or-later
#include "queryenvelope.h"

#include <algorithm>
#include <cstddef>

namespace mocapcut {

QueryEnvelope::QueryEnvelope(const float *query, int dims, const DtwBand &band)
    : mBand(band), mDims(dims)
{
    const int n = band.n;
    const int m = band.m;
    const std::ptrdiff_t stride = dims; // values between consecutive samples
    const size_t cells = static_cast<size_t>(m * stride);
    mLower.assign(cells, BandedDtw::kInfinity);
    mUpper.assign(cells, -BandedDtw::kInfinity);
    // Row ranges are monotone, so each row touches a contiguous run of columns.
    for (int i = 0; i < n; ++i) {
        int lo, hi;
        band.rowRange(i, lo, hi);
        const float *q = query + i * stride;
        for (int j = lo; j <= hi; ++j) {
            float *l = mLower.data() + j * stride;
            float *u = mUpper.data() + j * stride;
            for (int d = 0; d < dims; ++d) {
                l[d] = std::min(l[d], q[d]);
                u[d] = std::max(u[d], q[d]);
            }
        }
    }
}

float QueryEnvelope::lowerBound(const float *candidate, float abandonAbove) const
{
    float sum = 0.0f;
    const size_t total = mLower.size();
    const size_t dims = static_cast<size_t>(mDims);
    for (size_t k = 0; k < total; k += dims) {
        for (size_t d = 0; d < dims; ++d) {
            const float c = candidate[k + d];
            const float l = mLower[k + d];
            const float u = mUpper[k + d];
            const float t = c > u ? c - u : (c < l ? l - c : 0.0f);
            sum += t * t;
        }
        if (sum > abandonAbove)
            return sum;
    }
    return sum;
}

} // namespace mocapcut
