// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "openfailurereport.h"

#include <QObject>
#include <QPointer>
#include <QStringList>
#include <functional>
#include <memory>
#include <vector>

QT_BEGIN_NAMESPACE
class QMessageBox;
class QWidget;
QT_END_NAMESPACE

namespace mocapcut {

struct LibraryClip;

class AutosaveManager;
struct RecoveryInfo;
struct ExportOptions;
struct ExportResult;
class MotionDocument;
class Project;
class ProjectLock;
class ProjectPrefetch;
class TakeLoader;

/**
 * File operations of the editor: new / open take(s) / open project / save /
 * save as, recent files, the current take and the questions asked before
 * unsaved work is lost. Loading runs on a worker thread (BackgroundTask) so
 * the window stays responsive; errors are shown with the reader's message, those of files
 * opened together in one message once the readable ones are open (OpenFailureReport).
 *
 * Kept out of MainWindow so the window only wires widgets together.
 */
class DocumentController : public QObject {
    Q_OBJECT
public:
    /** dialogParent is used for file dialogs, message boxes and progress dialogs. */
    explicit DocumentController(QWidget *dialogParent, QObject *parent = nullptr);
    ~DocumentController() override;

    Project *project() const { return mProject; }
    /** Reads the motion of lazily opened takes (see TakeLoader). */
    TakeLoader *takeLoader() const { return mLoader; }
    MotionDocument *currentDocument() const { return mCurrent; }

    /** What to do with a project another MocapCut process has open. */
    enum class LockChoice { ReadOnly, OpenAnyway, Cancel };
    /** Without interaction, a locked project is opened this way (default read-only). */
    void setLockChoice(LockChoice choice) { mLockChoice = choice; }
    /**
     * Opened read-only because another process has it open: Save asks for a new file
     * (Save As) and never writes over the project.
     */
    bool isReadOnly() const { return mReadOnly; }
    /** The question asked when another process has the project open. */
    static QMessageBox *createLockQuestion(QWidget *parent, const QString &projectPath, const QString &holder);

    /** Without interaction (tests): no dialogs, errors go to errorOccurred, questions answer Discard. */
    void setInteractive(bool on) { mInteractive = on; }
    bool isInteractive() const { return mInteractive; }
    /**
     * Asked before an export replaces files in its folder (folder, the file names); true replaces
     * them. The default asks with a message box; without interaction the answer is no.
     */
    using OverwriteQuestion = std::function<bool(const QString &folder, const QStringList &files)>;
    void setOverwriteQuestion(OverwriteQuestion question) { mOverwriteQuestion = std::move(question); }

    QStringList recentFiles() const;
    static QString projectFilter();
    static QString takeFilter();
    /** True for the paths readTake() opens (a registered TakeFormat reads them). */
    static bool isTakePath(const QString &path);
    static bool isProjectPath(const QString &path);

    /**
     * Asks for the file the current take should use now (its source is missing or changed)
     * and relocates it; cuts and labels are kept. Returns false when cancelled or unreadable
     * (the reader's message is shown).
     */
    bool locateSourceDialog();
    /** The same without the dialog. */
    bool locateSource(const QString &path);

    /**
     * A project file already being read ahead (the editor's command line): an open of the
     * same file with the same cache location takes its result instead of reading it again.
     * Used once; dropped with the next project open or the controller.
     */
    void setPrefetch(std::unique_ptr<ProjectPrefetch> prefetch);

public slots:
    void setCurrentDocument(MotionDocument *doc);
    /** Closes the project (Save / Discard / Cancel first when it has changes) and starts an empty untitled one. */
    bool newProject();
    /**
     * File ▸ Close Project: asks to save changes as quitting does, then closes the project,
     * gives up its lock and leaves the window empty. False when cancelled.
     */
    bool closeProject();
    /** Asks for take files and adds them to the project. */
    bool openTakesDialog();
    bool openProjectDialog();
    /** Adds takes (BVH/AMC) to the project; a take already in it becomes current. */
    bool openTakes(const QStringList &paths);
    bool openProject(const QString &path);
    /**
     * Dispatches by extension: projects open, takes are added. The files that cannot be read
     * are reported together in one message after the others have opened.
     */
    bool openPaths(const QStringList &paths);
    bool save();
    bool saveAs();
    /** Before closing or replacing the project: Save / Discard / Cancel. Returns false on Cancel. */
    bool maybeSave();
    /**
     * Quitting or closing would lose something: the project changed since it was saved, except
     * an untitled one whose takes were only opened (no edit on any undo stack).
     */
    bool hasWorkToLose() const;
    void clearRecentFiles();
    /** Exports every clip of the current take that is not excluded (asks for a folder). */
    bool exportClipsDialog();
    /** Exports one clip of the current take (asks for a folder). */
    bool exportClipDialog(int clipIndex);
    /** Exports every clip of every take of the project (asks for a folder). */
    bool exportProjectDialog();
    bool exportClips(const QString &outDir);
    bool exportClip(int clipIndex, const QString &outDir);
    bool exportProject(const QString &outDir, bool curatedOnly = false);
    /** Exports the given clips of the project's takes, e.g. every "JumpJack" (asks for format and folder). */
    bool exportLibraryClipsDialog(const std::vector<LibraryClip> &clips);
    bool exportLibraryClips(const std::vector<LibraryClip> &clips, const QString &outDir);
    /** Applies the autosave interval from Preferences (0 minutes = off); follows its changes. */
    void applyAutosaveSettings();
    /** At start: offers recovery files left by a crashed session. */
    void offerRecovery();
    /**
     * Opens a recovery file as the project (offerRecovery()'s Recover): locks its project file
     * as openProject() does, asking when another window has it. False when cancelled or unreadable.
     */
    bool recover(const RecoveryInfo &info);
    /**
     * The question offerRecovery() asks: Recover (Yes), Delete (No) or Later (Ignore),
     * each button saying what it does, and the text repeating it in words.
     */
    static QMessageBox *createRecoveryQuestion(QWidget *parent, const RecoveryInfo &info);
    /** Where Save As starts: the last folder a project was opened from or saved to, else Documents. */
    QString proposedSavePath() const;

signals:
    void currentDocumentChanged(MotionDocument *doc);
    /** The user added a take to the project (openTakes()), with the candidates of the new-take detector. */
    void takeOpened(MotionDocument *doc);
    void recentFilesChanged();
    void errorOccurred(const QString &message);
    void statusMessage(const QString &message);
    /** A project was loaded or reset (window title, takes dock). */
    void projectReplaced();
    /** The project became read-only (opened while another window has it) or writable again (saved elsewhere). */
    void readOnlyChanged(bool readOnly);

private:
    /** While one lives, open failures are gathered and shown together when the last one goes. */
    class OpenBatch;
    void addRecent(const QString &path);
    void showError(const QString &title, const QString &message);
    /** After an export: the takes left out because their source files are missing (ExportResult::skipped), in one message. */
    void reportSkippedTakes(const QStringList &skipped);
    /** An open that failed (or opened with a warning): shown at once, or at the end of the batch. */
    void reportOpenFailure(const OpenFailureReport::Entry &entry);
    void showOpenFailures();
    /** overwriteChanged: the user confirmed replacing the file (Save As), even if another program changed it. */
    bool saveTo(const QString &path, bool overwriteChanged = false);
    QString askExportFolder();
    /** How a project another window holds is opened here. */
    enum class Access {
        Owner,    ///< this window holds the lock (or no lock file can be made there)
        ReadOnly, ///< no lock; saving asks for another file
        Shared    ///< "Open Anyway": no lock, the other window keeps it; saving to the file is allowed
    };
    /**
     * Takes path's lock into lock; asks (or uses mLockChoice) when another process has it (read-only
     * and shared: no lock). False: cancelled. The open project keeps its own lock until adoptLock().
     */
    bool lockProject(const QString &path, std::unique_ptr<ProjectLock> &lock, Access &access);
    /** mReadOnly and mSharedPath for a project opened with access at path. */
    void setAccess(const QString &path, Access access);
    /** The project now open is the one lock belongs to: gives up the previous project's lock. */
    void adoptLock(std::unique_ptr<ProjectLock> lock);
    void releaseLock();
    void setUpTakeLoader();
    bool confirmOverwrite(const QString &folder, const QStringList &files);
    /** An export on the worker thread: its options, and the progress it reports take by take (false = stop). */
    using ExportJob = std::function<ExportResult(const ExportOptions &, const std::function<bool(int done, int total)> &)>;
    /**
     * Runs job on a worker thread behind a progress dialog with Cancel; asks before it replaces
     * files and runs it again with overwrite on "Replace". False when it failed or was cancelled.
     */
    bool runExport(const QString &outDir, ExportOptions options, const ExportJob &job, ExportResult &result);

    QWidget *mDialogParent;
    Project *mProject;
    QPointer<MotionDocument> mCurrent;
    AutosaveManager *mAutosave = nullptr;
    TakeLoader *mLoader = nullptr;  ///< reads a take's motion when it is shown (lazy takes)
    bool mInteractive = true;
    std::unique_ptr<ProjectLock> mLock;
    std::unique_ptr<ProjectPrefetch> mPrefetch;
    bool mReadOnly = false;
    /**
     * The project file opened with Open Anyway: its lock stays with the window that holds it (so
     * closing this one never unlocks the other's project, and the command-line tool keeps
     * refusing), yet saving here goes to it; once the other window lets go, a save takes the lock.
     */
    QString mSharedPath;
    LockChoice mLockChoice = LockChoice::ReadOnly;
    OverwriteQuestion mOverwriteQuestion;
    OpenFailureReport mOpenFailures; ///< of the open batch under way
    int mOpenBatchDepth = 0;
};

} // namespace mocapcut
