// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace mocapcut {

/**
 * Zero-phase Gaussian low-pass filter of a sampled signal, parametrised in Hz.
 *
 * Why a Gaussian: it is the only smoothing kernel that never creates new local
 * extrema as it gets wider (scale-space causality), it has no overshoot or
 * ringing next to steps, and it is symmetric, hence zero phase. Those are
 * exactly the properties an extremum-based cut detector needs.
 *
 * cutoffHz is the half-power (-3 dB) frequency: |H(f)| = exp(-2 pi^2 sigma^2 f^2)
 * equals 1/sqrt(2) at f = cutoffHz, i.e. sigma = sqrt(ln 2) / (2 pi cutoffHz)
 * seconds, converted to frames with the frame time so 30 and 120 fps takes are
 * filtered alike. A sine at 0.1 x cutoff keeps 99.7 % of its amplitude, one at
 * 3 x cutoff keeps 4 %.
 *
 * Implementation: for sigma up to 10 frames (every cutoff >= 1.6 Hz at 120 fps,
 * >= 0.4 Hz at 30 fps) the exact sampled Gaussian, truncated at 4 sigma; for wider
 * kernels the recursive Gaussian of Young & van Vliet (1995), run forward and
 * backward, O(n) whatever the cutoff: within ~4 % of the exact gain up to
 * sigma = 64 frames, less accurate beyond (0.29 instead of 0.25 at twice the cutoff
 * for sigma = 106 frames, e.g. 0.3 Hz at 240 fps). Both use
 * odd-reflected edges (2 x[0] - x[i]) so the ends are neither pulled toward zero
 * nor flattened.
 */
class LowPassFilter {
public:
    /** Gaussian sigma in seconds for a -3 dB cutoff frequency in Hz. */
    static double sigmaSeconds(double cutoffHz);

    /**
     * Filters n samples of `in` into `out` (resized to n; in and out must not
     * overlap). cutoffHz <= 0 or a sigma below half a frame copies the input.
     * The only allocation is out's buffer (with a small tail used while filtering).
     */
    static void apply(const float *in, int n, double frameTime, double cutoffHz, std::vector<float> &out);

    /** Convenience overload. */
    static std::vector<float> apply(const std::vector<float> &in, double frameTime, double cutoffHz);
};

} // namespace mocapcut
