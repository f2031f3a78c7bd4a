// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * Tells a live autosave from an orphaned one. Every process that writes recovery files holds
 * a QLockFile "<pid>.session.lock" in the recovery folder for as long as it runs; a recovery
 * file whose writer's session lock is still held belongs to a running MocapCut and is not
 * offered for recovery (nor deleted) by another one. QLockFile checks the pid and the program
 * name recorded in the lock file, so a crashed writer's lock is stale at once, even if its pid
 * was given to another program.
 */
class AutosaveSession {
public:
    /** Takes this process's session lock in recoveryDirectory (again when the folder changed). */
    static void holdForThisProcess(const QString &recoveryDirectory);
    /** Whether the process pid that wrote a recovery file in recoveryDirectory still runs. */
    static bool isWriterRunning(const QString &recoveryDirectory, qint64 pid);
    static QString lockPathFor(const QString &recoveryDirectory, qint64 pid);
};

} // namespace mocapcut
