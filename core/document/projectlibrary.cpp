#include "projectlibrary.h"

#include "project.h"
#include "takecache.h"

namespace mocapcut {

SimilarityLibrary similarityLibraryOf(const Project &project, SequenceOptions options)
{
    SimilarityLibrary library(options);
    for (const MotionDocument *doc : project.takes()) {
        // A take opened from the feature cache and not shown yet: its cached sequence.
        CachedTake cached;
        if (!doc->features() && !doc->data().featureCacheFile.isEmpty() && options.sampleRate == SequenceOptions().sampleRate
            && readTakeCache(doc->data().featureCacheFile, doc->source().sha256, boneMapKey(doc->boneMapOverride()), CacheSequence,
                             cached, nullptr))
            library.addDownsampledTake(doc->name(), std::move(cached.sequence), doc->cutList());
        else
            library.addTake(doc->name(), doc->features(), doc->cutList());
    }
    library.prepare();
    return library;
}

} // namespace mocapcut
