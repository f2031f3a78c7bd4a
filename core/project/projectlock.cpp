// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectlock.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLockFile>

namespace mocapcut {

ProjectLock::ProjectLock(const QString &projectPath)
    : mProjectPath(QFileInfo(projectPath).absoluteFilePath())
    , mLock(std::make_unique<QLockFile>(lockPathFor(mProjectPath)))
{
    // Never stale by age: a project stays open for days. A lock whose process is gone
    // (checked by QLockFile through its pid and host name) is stale at once.
    mLock->setStaleLockTime(0);
}

ProjectLock::~ProjectLock() = default;

QString ProjectLock::lockPathFor(const QString &projectPath)
{
    return QFileInfo(projectPath).absoluteFilePath() + QStringLiteral(".lock");
}

ProjectLock::Result ProjectLock::tryLock()
{
    if (mLock->isLocked())
        return Result::Locked;
    if (mLock->tryLock(0))
        return Result::Locked;
    return mLock->error() == QLockFile::LockFailedError ? Result::HeldByOther : Result::Failed;
}

bool ProjectLock::isLocked() const
{
    return mLock->isLocked();
}

void ProjectLock::unlock()
{
    if (mLock->isLocked())
        mLock->unlock();
}

QString ProjectLock::holder() const
{
    qint64 pid = 0;
    QString host;
    QString app;
    if (!mLock->getLockInfo(&pid, &host, &app))
        return {};
    return QCoreApplication::translate("ProjectLock", "process %1 (%2) on %3").arg(pid).arg(app, host);
}

} // namespace mocapcut
