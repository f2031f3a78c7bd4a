// SPDX-License-Identifier: GPL-3.0-or-later
#include "similaritylibrary.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace mocapcut {

void SimilarityLibrary::addTake(const QString &name, const std::shared_ptr<const FeatureSignal> &features, const CutList &cuts)
{
    LibraryTake t;
    t.name = name;
    t.cuts = cuts;
    mTakes.push_back(std::move(t));
    mFeatures.push_back(features);
    mDownsampled.emplace_back();
}

void SimilarityLibrary::addDownsampledTake(const QString &name, FeatureSequence downsampled, const CutList &cuts)
{
    LibraryTake t;
    t.name = name;
    t.cuts = cuts;
    mTakes.push_back(std::move(t));
    mFeatures.push_back(nullptr);
    mDownsampled.push_back(std::move(downsampled));
}

void SimilarityLibrary::prepare()
{
    if (mFeatures.size() != mTakes.size())
        return; // prepared already
    std::vector<int> indices(mTakes.size());
    std::iota(indices.begin(), indices.end(), 0);
    std::vector<SequenceSums> sums(mTakes.size());
    QtConcurrent::blockingMap(indices, [&](int i) {
        const auto &f = mFeatures[static_cast<size_t>(i)];
        FeatureSequence &raw = mTakes[static_cast<size_t>(i)].raw;
        if (f && f->frameCount > 0)
            raw = mPreparer.downsample(*f);
        else
            raw = std::move(mDownsampled[static_cast<size_t>(i)]);
        sums[static_cast<size_t>(i)] = SequenceSums::of(raw);
    });
    mDownsampled.clear();
    mFeatures.clear();
    mStats = SequencePreparer::statistics(sums);
}

int SimilarityLibrary::dims() const
{
    for (const LibraryTake &t : mTakes)
        if (t.raw.length > 0)
            return mPreparer.normalisedDims();
    return 0;
}

void SimilarityLibrary::sequence(int index, FeatureSequence &out) const
{
    mPreparer.normaliseInto(mTakes[static_cast<size_t>(index)].raw, mStats, out);
}

FeatureSequence SimilarityLibrary::sequence(int index) const
{
    FeatureSequence out;
    sequence(index, out);
    return out;
}

} // namespace mocapcut
