// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/projectio.h"
#include "project/takecache.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>
#include <vector>

namespace mocapcut {

/** A take's source file as found on disk now. */
struct SourceFile {
    QString path;            ///< empty when there is none
    qint64 size = -1;
    qint64 modifiedMs = -1;  ///< ms since the epoch
    bool exists() const { return !path.isEmpty(); }
};

/** Where take's source is now: its relative path from projectDir first, then its absolute one; none when neither exists. */
SourceFile locateSource(const QString &projectDir, const TakeData &take);
/** locateSource()'s path: empty when the source is not there. */
QString existingSourceOf(const QString &projectDir, const TakeData &take);
/** The source index of a cache folder (see io/sourceindex.h). */
QString sourceIndexPath(const QString &cacheDir);
/** The header index of a cache folder (see io/cacheheaderindex.h). */
QString headerIndexPath(const QString &cacheDir);

/** How a project uses its feature caches. */
struct ProjectCacheOptions {
    CacheLocation location = CacheLocation::BesideProject;
    int jobs = 0;          ///< takes analysed in parallel; 0 = one per core
    bool rebuild = false;  ///< ignore existing caches: analyse every readable take again
    /** Untranslated notes for the log (a stale or broken cache being rebuilt); may be empty. Called on the caller's thread. */
    std::function<void(const QString &)> log;
};

/**
 * A project opened from its feature caches: the takes as values without motion or
 * features (TakeData::frameTime and the source state from the cache), and per take the
 * cache file to read features from.
 */
struct CachedProject {
    LoadedProject loaded;
    QString cacheDir;
    ProjectCacheOptions options;
    QStringList cacheFiles;    ///< per take: a checked cache file, empty when there is none (yet)
    std::vector<int> pending;  ///< takes whose source is readable but whose cache is missing, stale or broken
    /**
     * Sources hashed while opening: those whose size or time matched neither their cache's
     * record nor the source index's. 0 on an open after nothing changed on disk.
     */
    int hashedSources = 0;
    /**
     * Cache headers read from their files while opening: those the cache folder's header
     * index (headers.index) did not hold for the file as it is now. 0 on an open after
     * nothing changed on disk.
     */
    int headersRead = 0;
};

/**
 * Reads the project file and, per take, the header of its cache (from the cache folder's
 * header index while the cache file is the one indexed, else from the file, then indexed):
 * no motion is parsed. A
 * source whose size and time match the cache's record is trusted; one that differs is
 * looked up in the cache folder's source index, else hashed (not parsed, and recorded in
 * the index so the next open does not hash it again), and the cache of that hash used when
 * there is one. A take without a
 * usable cache goes to pending (analyseCachedTakes() builds it); a missing source with a
 * cache still has its frame time and features. Fails only when the project file is unreadable.
 */
bool openCachedProject(const QString &path, const ProjectCacheOptions &options, CachedProject &out, LoadError &error);

/**
 * Progress of analyseCachedTakes(): takes done, of total, and the name of the one that just
 * finished. Called from worker threads, one call at a time.
 */
using CacheProgress = std::function<void(int done, int total, const QString &name)>;

/**
 * Parses the pending takes (jobs at a time), writes their caches and updates their values
 * (state, frames, hash; the motion is dropped again). A source that cannot be read becomes
 * Missing with the reader's message. Stops early when cancel becomes true (the rest stays
 * pending). Returns the number of caches written.
 */
int analyseCachedTakes(CachedProject &project, const CacheProgress &progress = {}, const std::atomic<bool> *cancel = nullptr);

/** openCachedProject() then analyseCachedTakes(): every readable take has a cache. */
bool loadCachedProject(const QString &path, const ProjectCacheOptions &options, CachedProject &out, LoadError &error,
                       const CacheProgress &progress = {});

/**
 * Reads parts of take index's cache (see CachePart). false with a note in the log when it
 * has none or it turned out broken (the take then goes back to pending).
 */
bool readCachedParts(CachedProject &project, int index, int parts, CachedTake &out);

/** readCachedParts() without the bookkeeping on failure: safe to call from several threads at once. */
bool peekCachedParts(const CachedProject &project, int index, int parts, CachedTake &out);

} // namespace mocapcut
