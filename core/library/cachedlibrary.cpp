// SPDX-License-Identifier: GPL-3.0-or-later
#include "cachedlibrary.h"

#include "library/curatedlibrary.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace mocapcut {

SimilarityLibrary cachedSimilarityLibrary(CachedProject &project)
{
    const auto &takes = project.loaded.data.takes;
    const int count = static_cast<int>(takes.size());
    // Reading a thousand small sections is I/O and page faults: both cores, then the
    // failures (a damaged cache goes back to pending) one by one on this thread.
    std::vector<CachedTake> cached(static_cast<size_t>(count));
    std::vector<char> ok(static_cast<size_t>(count), 0);
    std::vector<int> indices(static_cast<size_t>(count));
    std::iota(indices.begin(), indices.end(), 0);
    const CachedProject &constProject = project;
    QtConcurrent::blockingMap(indices, [&](int i) {
        ok[static_cast<size_t>(i)] = peekCachedParts(constProject, i, CacheSequence, cached[static_cast<size_t>(i)]) ? 1 : 0;
    });
    SimilarityLibrary library;
    for (int i = 0; i < count; ++i) {
        CachedTake &c = cached[static_cast<size_t>(i)];
        if (!ok[static_cast<size_t>(i)] && !readCachedParts(project, i, CacheSequence, c))
            c.sequence = FeatureSequence();
        library.addDownsampledTake(takes[static_cast<size_t>(i)].name, std::move(c.sequence), takes[static_cast<size_t>(i)].cuts);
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
