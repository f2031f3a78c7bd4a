// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the feature-cache reader (container prologue, header, section table,
// section digests, then the meaning of every section) on arbitrary bytes, and the cache
// folder's source index on the same bytes. Neither file is ever trusted: whatever the
// bytes, it is read or refused with a reason, never a crash.
//
// Random bytes almost never get past the container's SHA-256 digests, so an input that does
// not start with the cache's magic ('M') is taken apart instead: a header (frame count, a
// frame time from a table, with or without a feature message) and sections (id byte, 16-bit
// length, bytes), put into a valid container by FeatureCacheWriter and then read. That way
// the fuzzer reaches the meaning of the sections (bone map, sequence, library samples) too.
#include "fuzz_common.h"

#include "analysis/bonedirections.h"
#include "project/takecache.h"
#include "io/featurecachefile.h"
#include "io/sourceindex.h"

#include <QByteArray>
#include <QString>

#include <cmath>
#include <cstring>

namespace {

/** The valid container of a header and sections described by data (see the file comment). */
QByteArray wrapped(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    FeatureCacheHeader h;
    h.sourceSha256 = QByteArray(64, 'a');
    h.boneMapKey = QByteArrayLiteral("auto");
    size_t at = 0;
    auto byte = [&]() -> uint8_t { return at < size ? data[at++] : 0; };
    qint32 frames = 0;
    for (int i = 0; i < 4; ++i)
        frames = qint32(quint32(frames) | (quint32(byte()) << (8 * i)));
    h.frameCount = frames;
    static const double kFrameTimes[] = {1.0 / 120, 1.0 / 30, 0.0, -1.0, 11.0, 1e-300};
    h.frameTime = kFrameTimes[byte() % (sizeof kFrameTimes / sizeof kFrameTimes[0])];
    if (byte() & 1)
        h.featureMessage = QStringLiteral("no features");
    FeatureCacheWriter writer;
    while (at < size) {
        const quint32 id = byte() % 8;
        const size_t length = size_t(byte()) | (size_t(byte()) << 8);
        const size_t n = std::min(length, size - std::min(at, size));
        writer.addSection(id, QByteArray(reinterpret_cast<const char *>(data + at), qsizetype(n)));
        at += n;
    }
    return writer.toBytes(h);
}

} // namespace

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    const bool raw = size > 0 && data[0] == 'M';
    const QByteArray bytes = raw ? QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size))
                                 : wrapped(data + (size > 0 ? 1 : 0), size > 0 ? size - 1 : 0);
    if (raw) {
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
        if (!l->hasSplitPoints && !l->splitPoints.empty())
            __builtin_trap(); // a cache without the section has none
        for (int c : l->splitPoints)
            if (c < 0 || c >= h.frameCount)
                __builtin_trap();
        if (!l->boneLengths.empty() && l->boneLengths.size() != size_t(kFeatureBoneCount))
            __builtin_trap();
        for (float v : l->boneLengths)
            if (!(v >= 0.0f) || !std::isfinite(v))
                __builtin_trap();
    }
    return 0;
}
