// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/projectcache.h"

#include <QString>
#include <QStringList>

#include <thread>

namespace mocapcut {

/**
 * openCachedProject() started ahead of the open that will ask for it: the editor starts
 * reading the project named on its command line on a worker thread as soon as it knows the
 * path, and builds its window meanwhile; the open then takes the result instead of reading
 * the file again (DocumentController::openProject()). Touches no QObject.
 */
class ProjectPrefetch {
public:
    /** Starts reading path (made absolute) with options; options.log is not used (see notes()). */
    ProjectPrefetch(const QString &path, const ProjectCacheOptions &options);
    /** Waits for the read: its result may still be writing the cache folder's indexes. */
    ~ProjectPrefetch();
    ProjectPrefetch(const ProjectPrefetch &) = delete;
    ProjectPrefetch &operator=(const ProjectPrefetch &) = delete;

    /** The absolute path being read. */
    const QString &path() const { return mPath; }
    /** Whether this read is the one an open of path with a cache at location would make. */
    bool matches(const QString &absolutePath, CacheLocation location) const;
    /**
     * Waits for the read and hands over its result (once: a second call gives the failure
     * "already taken"); the notes are what openCachedProject() logged, in order.
     */
    bool take(CachedProject &out, LoadError &error, QStringList &notes);

private:
    struct Result {
        bool ok = false;
        CachedProject cache;
        LoadError error;
        QStringList notes;
    };

    QString mPath;
    CacheLocation mLocation;
    Result mResult;       ///< written by mThread only, read once it has been joined
    std::thread mThread;
    bool mTaken = false;
};

} // namespace mocapcut
