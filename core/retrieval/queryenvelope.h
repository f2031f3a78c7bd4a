// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bandeddtw.h"

#include <vector>

namespace mocapcut {

/**
 * LB_Keogh for banded DTW between a query (n samples) and candidates of one length m.
 * Every warping path visits every candidate column j at least once, at a query row
 * the band allows for j; so the squared distance of c_j to the per-dimension
 * min/max envelope of those query rows, summed over j, never exceeds the DTW cost.
 * The envelope depends only on the query and m, so it is built once per candidate
 * length and the bound costs O(m * dims) per window instead of the DTW's O(m * r * dims).
 */
class QueryEnvelope {
public:
    QueryEnvelope() = default;
    /** Envelope of query (n x dims) for candidates of band.m samples (band.n == n). */
    QueryEnvelope(const float *query, int dims, const DtwBand &band);

    const DtwBand &band() const { return mBand; }
    /**
     * Lower bound of BandedDtw::cost(query, candidate, dims, band()); stops summing
     * (and returns a value > abandonAbove) as soon as it exceeds abandonAbove.
     */
    float lowerBound(const float *candidate, float abandonAbove = BandedDtw::kInfinity) const;

private:
    DtwBand mBand;
    int mDims = 0;
    std::vector<float> mLower;  ///< m x dims
    std::vector<float> mUpper;  ///< m x dims
};

} // namespace mocapcut
