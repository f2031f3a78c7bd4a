// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectprefetch.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

ProjectPrefetch::ProjectPrefetch(const QString &path, const ProjectCacheOptions &options)
    : mPath(QFileInfo(path).absoluteFilePath())
    , mLocation(options.location)
{
    ProjectCacheOptions worker = options;
    // The notes are collected with the result and handed over with it: the open logs them
    // on the GUI thread as a read of its own would.
    worker.log = [this](const QString &note) { mResult.notes << note; };
    mThread = std::thread([this, worker] {
        mResult.ok = openCachedProject(mPath, worker, mResult.cache, mResult.error);
        mResult.cache.options.log = nullptr; // it refers to this prefetch
    });
}

ProjectPrefetch::~ProjectPrefetch()
{
    if (mThread.joinable())
        mThread.join();
}

bool ProjectPrefetch::matches(const QString &absolutePath, CacheLocation location) const
{
    return !mTaken && absolutePath == mPath && location == mLocation;
}

bool ProjectPrefetch::take(CachedProject &out, LoadError &error, QStringList &notes)
{
    if (mTaken) {
        error = LoadError();
        error.file = mPath;
        error.message = QCoreApplication::translate("ProjectPrefetch", "the project file was already read ahead and handed over");
        return false;
    }
    mTaken = true;
    if (mThread.joinable())
        mThread.join();
    out = std::move(mResult.cache);
    error = std::move(mResult.error);
    notes = std::move(mResult.notes);
    return mResult.ok;
}

} // namespace mocapcut
