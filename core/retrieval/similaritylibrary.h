#pragma once

#include "featuresequence.h"
#include "model/cutlist.h"

#include <QString>

#include <memory>
#include <vector>

namespace mocapcut {

/** One take as the search sees it: name, clips and the prepared feature sequence. */
struct LibraryTake {
    QString name;
    CutList cuts;                    ///< clip ranges and labels at the time the library was built
    FeatureSequence sequence;        ///< empty (length 0) when the take has no features
};

/**
 * A snapshot of the takes to search, prepared once (down-sampled, normalised with
 * common statistics). Being a value, it can be searched on worker threads while the
 * user keeps editing the project.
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

    /** Down-samples and normalises every take (both cores); call after the last addTake(). */
    void prepare();

    int takeCount() const { return static_cast<int>(mTakes.size()); }
    const LibraryTake &take(int index) const { return mTakes[static_cast<size_t>(index)]; }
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
