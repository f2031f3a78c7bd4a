// SPDX-License-Identifier: GPL-3.0-or-later
#include "autosavesession.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLockFile>
#include <memory>

namespace mocapcut {

namespace {
std::unique_ptr<QLockFile> &sessionLock()
{
    static std::unique_ptr<QLockFile> lock;
    return lock;
}
} // namespace

QString AutosaveSession::lockPathFor(const QString &recoveryDirectory, qint64 pid)
{
    return recoveryDirectory + QLatin1Char('/') + QString::number(pid) + QStringLiteral(".session.lock");
}

void AutosaveSession::holdForThisProcess(const QString &recoveryDirectory)
{
    const QString path = lockPathFor(recoveryDirectory, QCoreApplication::applicationPid());
    std::unique_ptr<QLockFile> &lock = sessionLock();
    // Held already, unless the folder changed or its file was deleted under it.
    if (lock && lock->isLocked() && lock->fileName() == path && QFileInfo::exists(path))
        return;
    lock = std::make_unique<QLockFile>(path);
    lock->setStaleLockTime(0); // a session lasts as long as its process, however long that is
    if (!lock->tryLock(0))
        qWarning("Cannot take the autosave session lock %s", qPrintable(QDir::toNativeSeparators(path)));
}

bool AutosaveSession::isWriterRunning(const QString &recoveryDirectory, qint64 pid)
{
    if (pid <= 0)
        return false;
    if (pid == QCoreApplication::applicationPid())
        return true;
    QLockFile probe(lockPathFor(recoveryDirectory, pid));
    probe.setStaleLockTime(0);
    // tryLock() removes a lock whose process is gone and takes it; unlock() then deletes it.
    if (probe.tryLock(0)) {
        probe.unlock();
        return false;
    }
    return probe.error() == QLockFile::LockFailedError;
}

} // namespace mocapcut
