// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <memory>

QT_BEGIN_NAMESPACE
class QLockFile;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * "One project, one window": a QLockFile next to the project file
 * ("<project>.lock") held while a MocapCut process has the project open.
 * A lock left behind by a process that no longer runs (a crash, kill -9) is
 * stale and taken over silently; a live one is reported with who holds it and
 * never taken from it (a window that opens the project anyway holds no lock).
 */
class ProjectLock {
public:
    enum class Result {
        Locked,       ///< this process holds the lock now
        HeldByOther,  ///< another running process holds it (see holder())
        Failed        ///< the lock file cannot be created (read-only folder, ...)
    };

    explicit ProjectLock(const QString &projectPath);
    ~ProjectLock();
    ProjectLock(const ProjectLock &) = delete;
    ProjectLock &operator=(const ProjectLock &) = delete;

    /** Takes the lock unless a live process holds it. */
    Result tryLock();
    bool isLocked() const;
    void unlock();

    const QString &projectPath() const { return mProjectPath; }
    /** Translated "process 1234 (mocapcut) on host" of the other holder, empty if unknown. */
    QString holder() const;

    static QString lockPathFor(const QString &projectPath);

private:
    QString mProjectPath;
    std::unique_ptr<QLockFile> mLock;
};

} // namespace mocapcut
