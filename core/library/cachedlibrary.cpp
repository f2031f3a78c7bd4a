// SPDX-License-Identifier: GPL-3.0-or-later
#include "cachedlibrary.h"

#include "library/curatedlibrary.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace mocapcut {

SimilarityLibrary cachedSimilarityLibrary(CachedProject &project)
{
    const auto &takes = project.loaded.data.takes;
    // Reading a thousand small sections is I/O and page faults: both cores, then the
    // failures (a damaged cache goes back to pending) one by one on this thread.
    std::vector<CachedTake> cached(takes.size());
    std::vector<char> ok(takes.size(), 0);
    std::vector<size_t> indices(takes.size());
    std::iota(indices.begin(), indices.end(), size_t(0));
    const CachedProject &constProject = project;
    QtConcurrent::blockingMap(indices, [&](size_t i) {
        ok[i] = peekCachedParts(constProject, static_cast<int>(i), CacheSequence, cached[i]) ? 1 : 0;
    });
    SimilarityLibrary library;
    for (size_t i = 0; i < takes.size(); ++i) {
        CachedTake &c = cached[i];
        if (!ok[i] && !readCachedParts(project, static_cast<int>(i), CacheSequence, c))
            c.sequence = FeatureSequence();
        library.addDownsampledTake(takes[i].name, std::move(c.sequence), takes[i].cuts);
    }
    library.prepare();
    return library;
}

std::vector<CuratedTake> cachedCuratedTakes(CachedProject &project, int except)
{
    std::vector<CuratedTake> out;
    const auto &takes = project.loaded.data.takes;
    int i = -1;
    for (const TakeData &t : takes) {
        ++i;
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
