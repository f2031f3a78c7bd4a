// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectlibrary.h"

#include "document/project.h"
#include "project/takecache.h"

#include <QMutex>
#include <QtConcurrent/QtConcurrentMap>

namespace mocapcut {

SimilarityLibraryInputs similarityLibraryInputsOf(const Project &project, SequenceOptions options)
{
    SimilarityLibraryInputs in;
    in.options = options;
    in.takes.reserve(static_cast<size_t>(project.takeCount()));
    for (const MotionDocument *doc : project.takes()) {
        SimilarityLibraryInputs::Take t;
        t.name = doc->name();
        t.cuts = doc->cutList();
        t.features = doc->features();
        if (!t.features) {
            t.cacheFile = doc->data().featureCacheFile;
            t.sha256 = doc->source().sha256;
            t.cacheKey = cacheKeyOf(doc->data());
        }
        in.takes.push_back(std::move(t));
    }
    return in;
}

bool buildSimilarityLibrary(const SimilarityLibraryInputs &inputs, SimilarityLibrary &out, const LibraryBuildProgress &progress,
                            const std::atomic<bool> *cancel)
{
    const bool defaultRate = inputs.options.sampleRate == SequenceOptions().sampleRate;
    std::vector<size_t> lazy;
    for (size_t i = 0; i < inputs.takes.size(); ++i)
        if (!inputs.takes[i].features && !inputs.takes[i].cacheFile.isEmpty() && defaultRate)
            lazy.push_back(i);
    std::vector<FeatureSequence> cached(inputs.takes.size());
    std::vector<char> ok(inputs.takes.size(), 0);
    QMutex progressMutex;
    int done = 0;
    const int total = static_cast<int>(lazy.size());
    QtConcurrent::blockingMap(lazy, [&](size_t i) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return;
        const SimilarityLibraryInputs::Take &t = inputs.takes[i];
        CachedTake c;
        if (readTakeCache(t.cacheFile, t.sha256, t.cacheKey, CacheSequence, c, nullptr)) {
            cached[i] = std::move(c.sequence);
            ok[i] = 1;
        }
        if (progress) {
            QMutexLocker lock(&progressMutex);
            progress(++done, total);
        }
    });
    if (cancel && cancel->load())
        return false;
    SimilarityLibrary library(inputs.options);
    for (size_t i = 0; i < inputs.takes.size(); ++i) {
        const SimilarityLibraryInputs::Take &t = inputs.takes[i];
        if (ok[i])
            library.addDownsampledTake(t.name, std::move(cached[i]), t.cuts);
        else
            library.addTake(t.name, t.features, t.cuts);
    }
    library.prepare();
    if (cancel && cancel->load())
        return false;
    out = std::move(library);
    return true;
}

SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options)
{
    SimilarityLibrary library(options);
    buildSimilarityLibrary(similarityLibraryInputsOf(project, options), library);
    return library;
}

} // namespace mocapcut
