// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/featurecachefile.h"

#include <QByteArray>
#include <QHash>
#include <QString>
#include <QtGlobal>

namespace mocapcut {

/**
 * The identity of a cache file on disk: its size, modification time (nanoseconds) and,
 * where the system has them, its device and inode. The feature cache is written through
 * QSaveFile, so a rewritten file is a new inode with a new time even when its size and
 * millisecond happen to be the same.
 */
struct CacheFileIdentity {
    qint64 size = -1;
    qint64 modifiedNs = -1;
    quint64 device = 0;
    quint64 inode = 0;
    bool operator==(const CacheFileIdentity &o) const
    {
        return size == o.size && modifiedNs == o.modifiedNs && device == o.device && inode == o.inode;
    }
    bool operator!=(const CacheFileIdentity &o) const { return !(*this == o); }
};

/** The identity of the regular file at path; false when there is none. One stat(). */
bool cacheFileIdentity(const QString &path, CacheFileIdentity &out);

/**
 * The headers of a cache folder's files in one file (headers.index), so that opening a
 * project of 10,000 takes reads one file instead of opening 10,000: per cache file (by
 * name) the header it holds and the file's identity when that header was read or written.
 *
 * Like the source index it is a hint, never trusted blindly: a magic, a version and a
 * SHA-256 of the whole content are checked (a damaged, truncated or foreign file reads as
 * empty), and an entry is used only while the cache file's identity (size, time in
 * nanoseconds, inode) is still the recorded one; anything else means reading the file's own
 * header, as without the index. Saving replaces it atomically (QSaveFile); two processes
 * saving at once lose one's new entries, which costs reading those headers next time.
 */
class CacheHeaderIndex {
public:
    struct Entry {
        CacheFileIdentity file;
        FeatureCacheHeader header;
    };

    /** Reads path; false with *why when it is there but cannot be used (the index is then empty). A missing file is an empty index. */
    bool load(const QString &path, QString *why = nullptr);
    /** The same from bytes (tests, the fuzz corpus). */
    bool loadBytes(const QByteArray &bytes, QString *why = nullptr);
    /** Writes the index through QSaveFile; false with *why. */
    bool save(const QString &path, QString *why = nullptr) const;
    QByteArray toBytes() const;

    /** The header recorded for the cache file named fileName while it is still identity; null otherwise. */
    const FeatureCacheHeader *lookUp(const QString &fileName, const CacheFileIdentity &identity) const;
    void record(const QString &fileName, const CacheFileIdentity &identity, const FeatureCacheHeader &header);
    /** Drops the entry of fileName (its file is gone or broken). */
    void forget(const QString &fileName);
    int size() const { return static_cast<int>(mEntries.size()); }
    /** Entries recorded or dropped since load(). */
    bool isModified() const { return mModified; }

    static constexpr int kMaxEntries = 1000000;

private:
    QHash<QString, Entry> mEntries;
    bool mModified = false;
};

} // namespace mocapcut
