// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace mocapcut {

/**
 * The repetition period of a feature sequence, from its autocorrelation. Shared by the
 * similarity search (is a query cyclic, search it by one period) and the loop finder
 * (how long is one cycle of a clip).
 */
struct CyclePeriod {
    int period = 0;         ///< samples per cycle; 0 when no repetition was found
    float strength = 0.0f;  ///< normalised autocorrelation at that lag (1 = exact repetition)
    float dip = 0.0f;       ///< lowest autocorrelation between lag 1 and the period

    /** A cyclic sequence: a clear peak at least minStrength, well above the dip before it. */
    bool isCyclic(float minStrength, float minContrast) const { return period > 0 && strength >= minStrength && strength - dip >= minContrast; }
};

/**
 * Finds the period of a sequence (n x dims samples) from the first usedDims dimensions
 * (the bone angles, not their velocities): mean removed, the normalised
 * autocorrelation r(lag) = sum <x_t, x_t+lag> / sqrt(sum |x_t|^2 * sum |x_t+lag|^2)
 * is computed for lags up to maxLag, and the period is the smallest local maximum in
 * [minLag, maxLag] that reaches 85 % of the highest one (so the fundamental is chosen,
 * not a multiple of it). Allocates one buffer of n * usedDims values per call (once per query or clip).
 */
CyclePeriod detectPeriod(const float *query, int n, int dims, int usedDims, int minLag, int maxLag);

} // namespace mocapcut
