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
    std::vector<int> indices(mTakes.size());
    std::iota(indices.begin(), indices.end(), 0);
    std::vector<FeatureSequence> raw(mTakes.size());
    QtConcurrent::blockingMap(indices, [&](int i) {
        const auto &f = mFeatures[static_cast<size_t>(i)];
        if (f && f->frameCount > 0)
            raw[static_cast<size_t>(i)] = mPreparer.downsample(*f);
        else
            raw[static_cast<size_t>(i)] = std::move(mDownsampled[static_cast<size_t>(i)]);
    });
    mDownsampled.clear();
    std::vector<const FeatureSequence *> all;
    for (const FeatureSequence &r : raw)
        if (r.length > 0)
            all.push_back(&r);
    mStats = SequencePreparer::statistics(all);
    QtConcurrent::blockingMap(indices, [&](int i) {
        const FeatureSequence &r = raw[static_cast<size_t>(i)];
        if (r.length > 0)
            mTakes[static_cast<size_t>(i)].sequence = mPreparer.normalise(r, mStats);
    });
}

} // namespace mocapcut
