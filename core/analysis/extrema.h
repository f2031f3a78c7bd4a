// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace mocapcut {

/** A strict local extremum of a sampled signal. */
struct Extremum {
    int index = 0;       ///< sample index (middle of a plateau)
    bool isMaximum = false;
    float value = 0.0f;
};

/**
 * Local maxima and minima of v[0..n-1], in order; they alternate max/min.
 * A flat run of equal values counts once, at its middle (lower middle for an even
 * length), and only when both neighbouring distinct values are below (maximum)
 * or above (minimum) it; a run that rises then keeps rising is not an extremum.
 * The first and last samples (and plateaus touching them) are never extrema:
 * the signal continues beyond them in the take. out is cleared and refilled
 * (its capacity is kept, so reruns do not allocate).
 */
void findExtrema(const float *v, int n, std::vector<Extremum> &out);

} // namespace mocapcut
