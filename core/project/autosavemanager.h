// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/projectdata.h"

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

namespace mocapcut {

class Project;

/** A recovery file left behind by a session that did not close cleanly. */
struct RecoveryInfo {
    QString recoveryFile;   ///< absolute path of the recovery file
    QString projectPath;    ///< the project it belongs to; empty for an untitled project
    QDateTime savedAt;      ///< when it was written (UTC)
    int takeCount = 0;
    qint64 pid = 0;         ///< process that wrote it
    /**
     * The project file as the writer last read or saved it (size -1: not recorded, or no file
     * yet): a save after the recovery refuses to replace a file changed since then.
     */
    FileStamp projectStamp;
};

/**
 * Writes a recovery copy of a project to a separate file (never the user's own
 * project file): every interval() while there are unsaved changes, and
 * quietPeriod() after the last edit. The file is removed when the project is
 * saved (becomes unmodified) or closed cleanly (discard()).
 *
 * Recovery files live in recoveryDirectory() (default
 * QStandardPaths::AppLocalDataLocation + "/recovery"), one per process and project,
 * named after a hash of the project path and the process id: "<sha1>.mocapcut-recovery".
 * They are project JSON with an extra "recovery" object (projectPath, savedAt, pid) and
 * absolute source paths. Writes go through QSaveFile. A process that writes one holds its
 * AutosaveSession lock, so other processes leave its files alone.
 */
class AutosaveManager : public QObject {
    Q_OBJECT
public:
    explicit AutosaveManager(Project *project, QObject *parent = nullptr);
    ~AutosaveManager() override;

    int interval() const { return mIntervalTimer.interval(); }
    void setInterval(int ms);
    int quietPeriod() const { return mQuietTimer.interval(); }
    void setQuietPeriod(int ms);
    bool isEnabled() const { return mEnabled; }
    void setEnabled(bool enabled);

    /** Where this project's recovery goes (changes with the project path). */
    QString recoveryFile() const;
    /** Writes the recovery now if the project has unsaved changes; returns false on failure (see lastError()). */
    bool saveNow();
    /** Removes this project's recovery file (clean close). */
    void discard();
    const QString &lastError() const { return mLastError; }

    /** Directory for recovery files; tests point it elsewhere. */
    static QString recoveryDirectory();
    static void setRecoveryDirectory(const QString &dir);
    static QString recoveryFileFor(const QString &projectPath, qint64 pid);

    /**
     * Recovery files on disk whose writer is gone (crashed or killed), newest first: not
     * those of this process nor of another MocapCut that still runs. Offer them at start-up.
     */
    static QList<RecoveryInfo> findRecoveries();
    /**
     * Loads a recovery into project (its path set to the original project path,
     * marked modified so the user saves it). The recovery file stays (renamed to
     * this process's name and recording this process as its writer) until the project is saved, so a
     * second crash before the next autosave loses nothing. Loads the takes on the
     * calling thread.
     */
    static bool restore(const RecoveryInfo &info, Project &project, LoadError &error);
    /** Deletes a recovery file the user declined. */
    static bool removeRecovery(const RecoveryInfo &info);

signals:
    /** A recovery file was written (path). */
    void saved(const QString &recoveryFile);
    void failed(const QString &message);

private:
    void watchProject();
    void onEdited();
    void onModifiedChanged(bool modified);
    void onPathChanged();

    QPointer<Project> mProject;
    QTimer mIntervalTimer;
    QTimer mQuietTimer;
    QString mCurrentFile;
    QString mLastError;
    bool mEnabled = true;
    bool mDirty = false;
};

} // namespace mocapcut
