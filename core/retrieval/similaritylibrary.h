// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "featuresequence.h"
#include "model/cutlist.h"

#include <QString>

#include <memory>
#include <vector>

namespace mocapcut {

/** One take as the search sees it: name, clips and its down-sampled feature sequence. */
struct LibraryTake {
    QString name;
    CutList cuts;                    ///< clip ranges and labels at the time the library was built
    /**
     * The raw down-sampled angles (dims 8); length 0 when the take has no features. Its
     * length, step and frames are those of the normalised sequence (SimilarityLibrary::sequence()).
     */
    FeatureSequence raw;
};

/**
 * A snapshot of the takes to search, prepared once (down-sampled, statistics over the
 * library). Being a value, it can be searched on worker threads while the user keeps
 * editing the project.
 *
 * It keeps each take's raw sequence only: the normalised one (with velocities, twice the
 * size) is made from it when a search reaches the take, into a buffer the search reuses.
 * A library of a thousand takes so holds 32 MB instead of 96 MB, and what it does not hold
 * it never touches: on a machine where a first-touched page costs 10 us that was most of
 * a search.
 */
class SimilarityLibrary {
public:
    explicit SimilarityLibrary(SequenceOptions options = {}) : mPreparer(options) {}

    /** Adds a take; features may be null (the take is kept so indices match, but never matches). */
    void addTake(const QString &name, const std::shared_ptr<const FeatureSignal> &features, const CutList &cuts);

    /**
     * Adds a take by its down-sampled raw sequence (SequencePreparer::downsample() with this
     * library's options, e.g. from the feature cache): no bone angles needed. An empty
     * sequence never matches.
     */
    void addDownsampledTake(const QString &name, FeatureSequence downsampled, const CutList &cuts);

    /** Down-samples every take and computes the library's statistics (both cores); call after the last addTake(). */
    void prepare();

    int takeCount() const { return static_cast<int>(mTakes.size()); }
    const LibraryTake &take(int index) const { return mTakes[static_cast<size_t>(index)]; }
    /** Values per sample of the normalised sequences; 0 when no take has features. */
    int dims() const;
    /** Take index's normalised sequence into out, reusing out's buffer (length 0 when the take has no features). */
    void sequence(int index, FeatureSequence &out) const;
    FeatureSequence sequence(int index) const;
    const FeatureStats &stats() const { return mStats; }
    const SequencePreparer &preparer() const { return mPreparer; }

private:
    SequencePreparer mPreparer;
    std::vector<LibraryTake> mTakes;
    std::vector<std::shared_ptr<const FeatureSignal>> mFeatures;
    std::vector<FeatureSequence> mDownsampled; ///< per take; used when its features are null
    FeatureStats mStats;
};

} // namespace mocapcut
