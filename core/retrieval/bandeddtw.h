// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>
#include <vector>

namespace mocapcut {

/**
 * The Sakoe-Chiba band for sequences of different lengths: row i of an n x m cost
 * matrix may use columns within radius of the diagonal i*(m-1)/(n-1). Shared by the
 * DTW and its lower bound so both see exactly the same set of warping paths.
 */
struct DtwBand {
    int n = 0;
    int m = 0;
    int radius = 0;

    /**
     * Band for lengths n, m with radius = fraction * max(n, m), widened when needed so
     * consecutive rows overlap (a warping path always exists) and at least minRadius.
     */
    static DtwBand make(int n, int m, double fraction, int minRadius = 1);
    /** Columns [lo, hi] that row i may use. */
    void rowRange(int i, int &lo, int &hi) const;
};

/**
 * Dynamic time warping inside a band with squared Euclidean cell costs. Keeps two
 * preallocated rows: after the first call for the largest size, cost() allocates nothing.
 * Early abandoning: as soon as a whole row exceeds abandonAbove, no path can end below
 * it (costs are non-negative) and cost() returns +infinity. Not thread-safe: one
 * instance per thread.
 */
class BandedDtw {
public:
    static constexpr float kInfinity = std::numeric_limits<float>::infinity();

    /** Makes room for candidates up to maxLength samples (optional; cost() grows on demand). */
    void reserve(int maxLength);

    /**
     * Accumulated cost of the best warping path between a (n x dims) and b (m x dims)
     * inside band (band.n == n, band.m == m), or +infinity if it exceeds abandonAbove.
     */
    float cost(const float *a, const float *b, int dims, const DtwBand &band,
               float abandonAbove = kInfinity);

private:
    std::vector<float> mPrev;
    std::vector<float> mCur;
};

/** Squared Euclidean distance of two dims-vectors. */
inline float squaredDistance(const float *a, const float *b, int dims)
{
    float s = 0.0f;
    for (int d = 0; d < dims; ++d) {
        const float t = a[d] - b[d];
        s += t * t;
    }
    return s;
}

} // namespace mocapcut
