// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/featuresignal.h"

#include <array>
#include <vector>

namespace mocapcut {

/**
 * A take's bone-angle features prepared for retrieval: down-sampled to a few samples
 * per second (DTW is quadratic in the length, and 10-15 Hz keeps every limb swing),
 * each dimension normalised, optionally with velocities appended.
 * Sample s covers the original frames [firstFrame + s*step, firstFrame + (s+1)*step - 1].
 */
struct FeatureSequence {
    int dims = 0;        ///< values per sample (8 angles, 16 with velocities)
    int length = 0;      ///< number of samples
    int firstFrame = 0;  ///< original frame of sample 0 (a leading T-pose frame is skipped)
    int step = 1;        ///< original frames per sample
    int frameCount = 0;  ///< frames of the original take
    std::vector<float> values;  ///< length x dims, row-major

    const float *sample(int s) const { return values.data() + static_cast<size_t>(s) * static_cast<size_t>(dims); }
    /** First original frame of sample s. */
    int frameOfSample(int s) const { return firstFrame + s * step; }
    /** Last original frame of sample s (clamped to the take). */
    int lastFrameOfSample(int s) const;
    /** Sample whose frames contain frame (clamped to [0, length-1]). */
    int sampleOfFrame(int frame) const;
};

/** Options of SequencePreparer. */
struct SequenceOptions {
    double sampleRate = 12.0;     ///< target samples per second
    bool velocity = true;         ///< append per-dimension velocities
    float velocityWeight = 0.7f;  ///< weight of the (normalised) velocity dimensions
};

/**
 * What statistics() needs of one take's raw sequence: sums of the angles, their squares and
 * their squared steps. Summed per take (on any thread) and then over the takes in order, so
 * a library gets the same statistics however its takes were read.
 */
struct SequenceSums {
    std::array<double, kLimbBoneCount> sum{};
    std::array<double, kLimbBoneCount> sum2{};
    std::array<double, kLimbBoneCount> vsum2{};
    double count = 0;   ///< samples
    double vcount = 0;  ///< steps between consecutive samples

    static SequenceSums of(const FeatureSequence &raw);
    void add(const SequenceSums &other);
};

/** Per-dimension mean and scale over a library (so every take is normalised alike). */
struct FeatureStats {
    std::array<float, kLimbBoneCount> mean{};
    std::array<float, kLimbBoneCount> scale{};     ///< 1 / standard deviation of the angle
    std::array<float, kLimbBoneCount> velScale{};  ///< 1 / standard deviation of the velocity
};

/**
 * Turns FeatureSignals into FeatureSequences in two passes: downsample() each take
 * (box average, which is also the low-pass filter that avoids aliasing), statistics()
 * over all of them, then normalise() each with the common statistics. Normalising per
 * dimension keeps the small forearm angles from being drowned by the thighs.
 */
class SequencePreparer {
public:
    explicit SequencePreparer(SequenceOptions options = {}) : mOptions(options) {}
    const SequenceOptions &options() const { return mOptions; }

    /** Original frames per sample for a take with this frame time (>= 1). */
    int stepFor(double frameTime) const;
    /** Box-averaged raw angles (dims 8), skipping a leading reference frame. */
    FeatureSequence downsample(const FeatureSignal &features) const;
    /** Means and scales of the angles and their velocities over raw sequences. */
    static FeatureStats statistics(const std::vector<const FeatureSequence *> &raw);
    /** The same from each take's sums, added in order. */
    static FeatureStats statistics(const std::vector<SequenceSums> &perTake);
    /** Normalised sequence (dims 8, or 16 with velocities) from a raw one. */
    FeatureSequence normalise(const FeatureSequence &raw, const FeatureStats &stats) const;
    /** The same into out, reusing its buffer (a search normalises take after take into one). */
    void normaliseInto(const FeatureSequence &raw, const FeatureStats &stats, FeatureSequence &out) const;
    /** Values per sample of a normalised sequence: 8 angles, and their velocities when asked for. */
    int normalisedDims() const { return mOptions.velocity ? 2 * kLimbBoneCount : kLimbBoneCount; }

private:
    SequenceOptions mOptions;
};

} // namespace mocapcut
