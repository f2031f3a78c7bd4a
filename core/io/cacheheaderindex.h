// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/featurecachefile.h"
#include "io/filestamp.h"
#include "io/keyedindex.h"

#include <QString>

namespace mocapcut {

/** What the cache header index holds per cache file, and how it is written. */
struct CacheHeaderIndexCodec {
    struct Entry {
        FileIdentity file; ///< the cache file when its header was read or written
        FeatureCacheHeader header;
    };
    static const indexfile::Format format;
    static void write(QDataStream &s, const Entry &e);
    static void read(QDataStream &s, Entry &e);
};

/**
 * The headers of a cache folder's files in one file (headers.index), so that opening a
 * project of 10,000 takes reads one file instead of opening 10,000: per cache file (by
 * name) the header it holds and the file's identity when that header was read or written.
 *
 * Like the source index it is a hint, never trusted blindly: a magic, a version and a
 * SHA-256 of the whole content are checked (a damaged, truncated or foreign file reads as
 * empty), and an entry is used only while the cache file's identity (size, time in
 * nanoseconds, inode) is still the recorded one: the feature cache is written through
 * QSaveFile, so a rewritten file is a new inode. Anything else means reading the file's own
 * header, as without the index. Saving replaces it atomically (QSaveFile); two processes
 * saving at once lose one's new entries, which costs reading those headers next time.
 */
class CacheHeaderIndex : public indexfile::KeyedIndex<CacheHeaderIndexCodec> {
public:
    /** The header recorded for the cache file named fileName while it is still identity; null otherwise. */
    const FeatureCacheHeader *lookUp(const QString &fileName, const FileIdentity &identity) const;
    void record(const QString &fileName, const FileIdentity &identity, const FeatureCacheHeader &header);
    /** Drops the entry of fileName (its file is gone or broken). */
    void forget(const QString &fileName);
};

} // namespace mocapcut
