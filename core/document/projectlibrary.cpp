#include "projectlibrary.h"

#include "project.h"
#include "takecache.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace mocapcut {

SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options)
{
    // Takes opened from the feature cache and not shown yet have no features: their cached
    // down-sampled sequence stands in (same values), read on both cores.
    struct Cached {
        QString file;
        QByteArray sha;
        QByteArray key;
        CachedTake take;
        bool ok = false;
    };
    const QList<MotionDocument *> &docs = project.takes();
    std::vector<Cached> cached(static_cast<size_t>(docs.size()));
    std::vector<int> lazy;
    const bool defaultRate = options.sampleRate == SequenceOptions().sampleRate;
    for (int i = 0; i < docs.size(); ++i) {
        const MotionDocument *doc = docs[i];
        if (doc->features() || doc->data().featureCacheFile.isEmpty() || !defaultRate)
            continue;
        cached[static_cast<size_t>(i)] = {doc->data().featureCacheFile, doc->source().sha256, cacheKeyOf(doc->data()), {}, false};
        lazy.push_back(i);
    }
    QtConcurrent::blockingMap(lazy, [&cached](int i) {
        Cached &c = cached[static_cast<size_t>(i)];
        c.ok = readTakeCache(c.file, c.sha, c.key, CacheSequence, c.take, nullptr);
    });
    SimilarityLibrary library(options);
    for (int i = 0; i < docs.size(); ++i) {
        const MotionDocument *doc = docs[i];
        Cached &c = cached[static_cast<size_t>(i)];
        if (c.ok)
            library.addDownsampledTake(doc->name(), std::move(c.take.sequence), doc->cutList());
        else
            library.addTake(doc->name(), doc->features(), doc->cutList());
    }
    library.prepare();
    return library;
}

} // namespace mocapcut
