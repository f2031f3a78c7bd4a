// libFuzzer target: the feature-cache reader (container prologue, header, section table,
// section digests, then the meaning of every section) on arbitrary bytes, and the cache
// folder's source index on the same bytes. Neither file is ever trusted: whatever the
// bytes, it is read or refused with a reason, never a crash.
#include "fuzz_common.h"

#include "analysis/bonedirections.h"
#include "document/takecache.h"
#include "io/sourceindex.h"

#include <QByteArray>
#include <QString>

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    const QByteArray bytes = QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    {
        SourceIndex index;
        QString why;
        if (!index.loadBytes(bytes, &why) && (why.isEmpty() || index.size() != 0))
            __builtin_trap(); // refused: with a reason, and nothing kept
        if (index.size() > SourceIndex::kMaxEntries)
            __builtin_trap();
    }
    CachedTake cached;
    QString why;
    if (!readTakeCacheBytes(bytes, {}, {}, CacheFeatures | CacheSequence | CacheLabelSamples, cached, &why)) {
        if (why.isEmpty())
            __builtin_trap();
        return 0;
    }
    // Accepted: what the readers of the cache index must be consistent.
    const FeatureCacheHeader &h = cached.header;
    if (h.frameCount < 0 || !(h.frameTime >= 0))
        __builtin_trap();
    if (const FeatureSignal *f = cached.features.get()) {
        if (f->frameCount != h.frameCount || f->q.size() != size_t(h.frameCount) || f->angles.size() != f->q.size() * kLimbBoneCount)
            __builtin_trap();
    }
    const FeatureSequence &s = cached.sequence;
    if (s.values.size() != size_t(s.length) * size_t(s.dims))
        __builtin_trap();
    if (const LabelSamples *l = cached.labelSamples.get()) {
        if (l->means.size() != size_t(l->m) * kBoneDirectionDims)
            __builtin_trap();
        for (int c : l->changePoints)
            if (c < 0 || c >= h.frameCount)
                __builtin_trap();
    }
    return 0;
}
