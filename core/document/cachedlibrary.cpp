#include "cachedlibrary.h"

#include "curatedlibrary.h"

namespace mocapcut {

SimilarityLibrary cachedSimilarityLibrary(CachedProject &project)
{
    SimilarityLibrary library;
    const auto &takes = project.loaded.data.takes;
    for (int i = 0; i < static_cast<int>(takes.size()); ++i) {
        CachedTake cached;
        if (!readCachedParts(project, i, CacheSequence, cached))
            cached.sequence = FeatureSequence();
        library.addDownsampledTake(takes[static_cast<size_t>(i)].name, std::move(cached.sequence), takes[static_cast<size_t>(i)].cuts);
    }
    library.prepare();
    return library;
}

std::vector<CuratedTake> cachedCuratedTakes(CachedProject &project, int except)
{
    std::vector<CuratedTake> out;
    const auto &takes = project.loaded.data.takes;
    for (int i = 0; i < static_cast<int>(takes.size()); ++i) {
        const TakeData &t = takes[static_cast<size_t>(i)];
        if (i == except || project.cacheFiles.value(i).isEmpty() || !t.featureMessage.isEmpty() || !isCurated(t.cuts, true))
            continue;
        CachedTake cached;
        if (!readCachedParts(project, i, CacheLabelSamples, cached) || !cached.labelSamples)
            continue;
        CuratedTake c;
        c.samples = std::move(cached.labelSamples);
        curatedCutsAndLabels(t.cuts, c);
        out.push_back(std::move(c));
    }
    return out;
}

} // namespace mocapcut
