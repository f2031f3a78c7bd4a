// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <limits>
#include <vector>

namespace mocapcut {

/**
 * Subsequence DTW (Müller, "Fundamentals of Music Processing", 7.2) with an asymmetric
 * step pattern: every query sample i is aligned to exactly one sample j(i) of the
 * library stretch y, with j(0) free (the match may begin anywhere), j(i) - j(i-1) in
 * {0, 1, 2} and never 0 twice in a row. So the local tempo stays between 1/2 and 2 and a
 * match of an n-sample query spans between ceil(n/2) and 2n - 1 library samples.
 *
 * Why asymmetric: the cost of every alignment is a sum of exactly n cell costs, so
 * dividing by n normalises by path length exactly. The dynamic programme therefore
 * minimises the very distance that is reported (mean squared feature distance per query
 * sample), and distances of matches of different lengths compare directly; with the
 * symmetric pattern the divisor depends on the path, and the minimum of the sum favours
 * short matches.
 *
 * Two preallocated row sets (grown on demand); not thread-safe: one instance per thread.
 */
class SubsequenceDtw {
public:
    static constexpr float kInfinity = std::numeric_limits<float>::infinity();

    /**
     * For every end j of y (m x dims samples): endCost[j] = the smallest mean cell cost of
     * an alignment of the whole query (n x dims) that ends at j, and start[j] = where that
     * alignment begins (+infinity and -1 where none ends). Stops early, leaving every
     * cost +infinity, when a whole query row already exceeds abandonAbove (a mean cost)
     * or *cancel becomes true; returns false then.
     */
    bool align(const float *query, int n, const float *y, int m, int dims, float *endCost, int *start,
               float abandonAbove = kInfinity, const std::atomic<bool> *cancel = nullptr);

private:
    std::vector<float> mPrevA, mPrevZ, mCurA, mCurZ;  ///< accumulated cost, arrived by a 1/2-step or a 0-step
    std::vector<int> mPrevSA, mPrevSZ, mCurSA, mCurSZ; ///< start sample of the best path into the cell
};

} // namespace mocapcut
