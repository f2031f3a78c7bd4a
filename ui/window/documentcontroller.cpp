// SPDX-License-Identifier: GPL-3.0-or-later
#include "documentcontroller.h"

#include "backgroundtask.h"
#include "exportfolderdialog.h"
#include "exportformatdialog.h"
#include "project/autosavemanager.h"
#include "project/libraryclips.h"
#include "document/project.h"
#include "project/projectexport.h"
#include "project/projectio.h"
#include "project/projectcache.h"
#include "project/projectlock.h"
#include "project/projectprefetch.h"
#include "project/takeloader.h"
#include "io/takeformat.h"
#include "io/clipexporter.h"
#include "io/projectformat.h"
#include "io/projectwriter.h"
#include "library/takesummary.h"

#include <QCoreApplication>
#include <QDir>
#include <QLocale>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QWidget>

#include "preferences.h"

namespace mocapcut {

namespace {
constexpr int kMaxRecent = 10;
const char *const kRecentKey = "recentFiles";
} // namespace

class DocumentController::OpenBatch {
public:
    explicit OpenBatch(DocumentController *controller) : mController(controller) { ++mController->mOpenBatchDepth; }
    ~OpenBatch()
    {
        if (--mController->mOpenBatchDepth == 0)
            mController->showOpenFailures();
    }
    OpenBatch(const OpenBatch &) = delete;
    OpenBatch &operator=(const OpenBatch &) = delete;

private:
    DocumentController *mController;
};

DocumentController::DocumentController(QWidget *dialogParent, QObject *parent)
    : QObject(parent)
    , mDialogParent(dialogParent)
    , mProject(new Project(this))
    , mAutosave(new AutosaveManager(mProject, this))
{
    connect(mAutosave, &AutosaveManager::failed, this, &DocumentController::statusMessage);
    applyAutosaveSettings();
    connect(&Preferences::instance(), &Preferences::autosaveMinutesChanged, this, &DocumentController::applyAutosaveSettings);
    connect(mProject, &Project::takeRemoved, this, [this] {
        if (!mCurrent || mProject->indexOf(mCurrent) < 0)
            setCurrentDocument(mProject->take(0));
    });
    setUpTakeLoader();
}

DocumentController::~DocumentController() = default;

QMessageBox *DocumentController::createLockQuestion(QWidget *parent, const QString &projectPath, const QString &holder)
{
    const QString file = QDir::toNativeSeparators(projectPath);
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Project Already Open"),
                                holder.isEmpty() ? tr("%1 is open in another MocapCut window.").arg(file)
                                                 : tr("%1 is open in another MocapCut window (%2).").arg(file, holder),
                                QMessageBox::Cancel, parent);
    box->setObjectName(QStringLiteral("lockQuestion"));
    QPushButton *readOnly = box->addButton(tr("Open &Read-Only"), QMessageBox::AcceptRole);
    readOnly->setObjectName(QStringLiteral("lockReadOnly"));
    QPushButton *anyway = box->addButton(tr("Open &Anyway"), QMessageBox::DestructiveRole);
    anyway->setObjectName(QStringLiteral("lockOpenAnyway"));
    box->setInformativeText(tr("Read-only lets you look and edit, but saving asks for a new file.\n"
                               "Open Anyway lets both windows save to the same file; the other window keeps the lock, "
                               "and a window whose file the other saved meanwhile is told so and saves under a new name."));
    box->setDefaultButton(readOnly);
    return box;
}

bool DocumentController::lockProject(const QString &path, std::unique_ptr<ProjectLock> &lock, Access &access)
{
    access = Access::Owner;
    lock = std::make_unique<ProjectLock>(path);
    if (lock->tryLock() == ProjectLock::Result::HeldByOther) {
        LockChoice choice = mLockChoice;
        if (mInteractive) {
            QMessageBox *box = createLockQuestion(mDialogParent, path, lock->holder());
            box->exec();
            const QString clicked = box->clickedButton() ? box->clickedButton()->objectName() : QString();
            delete box;
            choice = clicked == QLatin1String("lockReadOnly")     ? LockChoice::ReadOnly
                   : clicked == QLatin1String("lockOpenAnyway") ? LockChoice::OpenAnyway
                                                                : LockChoice::Cancel;
        }
        if (choice == LockChoice::Cancel)
            return false;
        access = choice == LockChoice::ReadOnly ? Access::ReadOnly : Access::Shared;
        lock.reset();
    }
    // A folder where no lock file can be made (a read-only share) opens normally: nothing to protect.
    if (lock && !lock->isLocked())
        lock.reset();
    return true;
}

void DocumentController::setAccess(const QString &path, Access access)
{
    mReadOnly = access == Access::ReadOnly;
    mSharedPath = access == Access::Shared ? QFileInfo(path).absoluteFilePath() : QString();
}

void DocumentController::setPrefetch(std::unique_ptr<ProjectPrefetch> prefetch)
{
    mPrefetch = std::move(prefetch);
}

void DocumentController::adoptLock(std::unique_ptr<ProjectLock> lock)
{
    mLock = std::move(lock); // the old one unlocks in its destructor
}

void DocumentController::releaseLock()
{
    mLock.reset(); // QLockFile unlocks in its destructor
}

QString DocumentController::projectFilter()
{
    return tr("MocapCut projects (*.%1)").arg(ProjectFormat::suffix());
}

bool DocumentController::locateSourceDialog()
{
    if (!mCurrent)
        return false;
    const QString old = mCurrent->source().absolutePath;
    const QString path = QFileDialog::getOpenFileName(mDialogParent, tr("Locate %1").arg(mCurrent->name()),
                                                      QFileInfo(old).absolutePath(), takeFilter());
    return !path.isEmpty() && locateSource(path);
}

bool DocumentController::locateSource(const QString &path)
{
    if (!mCurrent)
        return false;
    QString error;
    if (!mCurrent->relocate(path, &error)) {
        if (mInteractive)
            QMessageBox::warning(mDialogParent, tr("Locate Source File"), error);
        emit statusMessage(error);
        return false;
    }
    emit statusMessage(tr("%1 now uses %2.").arg(mCurrent->name(), QDir::toNativeSeparators(path)));
    return true;
}

void DocumentController::setUpTakeLoader()
{
    mLoader = new TakeLoader(mProject, this);
    connect(this, &DocumentController::currentDocumentChanged, mLoader, &TakeLoader::show);
    connect(mLoader, &TakeLoader::loadingStarted, this, [this](MotionDocument *doc) {
        emit statusMessage(tr("Reading %1\u2026").arg(doc->name()));
    });
    connect(mLoader, &TakeLoader::loadingFinished, this, [this](MotionDocument *doc) {
        emit statusMessage(tr("%1: %n frame(s)", nullptr, doc->frameCount()).arg(doc->name()));
    });
    connect(mLoader, &TakeLoader::loadFailed, this, [this](MotionDocument *, const QString &message) { emit statusMessage(message); });
    // The analysis's progress has its own place in the status bar (AnalysisProgress): as
    // messages, its updates would hide every other message for as long as it runs.
    connect(mLoader, &TakeLoader::analysisFinished, this, [this](int written) {
        emit statusMessage(tr("Feature cache: %n take(s) analysed", nullptr, written));
    });
}

QString DocumentController::takeFilter()
{
    return takeNameFilter();
}

bool DocumentController::isTakePath(const QString &path)
{
    return TakeFormat::forPath(path) != nullptr;
}

bool DocumentController::isProjectPath(const QString &path)
{
    return QFileInfo(path).suffix().compare(ProjectFormat::suffix(), Qt::CaseInsensitive) == 0;
}

void DocumentController::setCurrentDocument(MotionDocument *doc)
{
    if (mCurrent == doc)
        return;
    mCurrent = doc;
    mProject->undoGroup()->setActiveStack(doc ? doc->undoStack() : nullptr);
    emit currentDocumentChanged(doc);
}

void DocumentController::showError(const QString &title, const QString &message)
{
    emit errorOccurred(message);
    if (mInteractive)
        QMessageBox::warning(mDialogParent, title, message);
}

void DocumentController::reportOpenFailure(const OpenFailureReport::Entry &entry)
{
    emit errorOccurred(entry.message);
    mOpenFailures.add(entry);
    if (mOpenBatchDepth == 0)
        showOpenFailures();
}

void DocumentController::showOpenFailures()
{
    if (mInteractive && !mOpenFailures.isEmpty()) {
        QMessageBox *box = mOpenFailures.createMessageBox(mDialogParent);
        mOpenFailures.clear(); // before exec(): an open started meanwhile starts its own report
        box->exec();
        delete box;
    }
    mOpenFailures.clear();
}

bool DocumentController::maybeSave()
{
    if (!mProject->isModified())
        return true;
    if (!mInteractive)
        return true;
    if (!hasWorkToLose()) {
        mAutosave->discard(); // nothing the next start should offer back
        return true;
    }
    const auto answer = QMessageBox::warning(
        mDialogParent, tr("Unsaved Changes"),
        tr("The project has unsaved changes. Do you want to save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    if (answer != QMessageBox::Discard)
        return false;
    // Thrown away on purpose: the next start must not offer them back as lost work.
    mAutosave->discard();
    return true;
}

bool DocumentController::hasWorkToLose() const
{
    if (!mProject->isModified())
        return false;
    // Takes only looked at in an untitled project (opened, played, no edit) open again as they
    // are: quitting then asks nothing. A take changed without an undo entry (recovered after a
    // crash, its file located elsewhere) is modified, and is work.
    if (!mProject->path().isEmpty())
        return true;
    for (const MotionDocument *d : mProject->takes())
        if (d->isModified() || d->undoStack()->count() > 0)
            return true;
    return false;
}

bool DocumentController::newProject()
{
    return closeProject();
}

bool DocumentController::closeProject()
{
    if (!maybeSave())
        return false;
    setCurrentDocument(nullptr);
    mLoader->clear();
    mProject->clear();
    releaseLock();
    setAccess(QString(), Access::Owner);
    emit projectReplaced();
    return true;
}

bool DocumentController::openTakesDialog()
{
    QSettings settings;
    const QStringList paths = QFileDialog::getOpenFileNames(
        mDialogParent, tr("Open Takes"), settings.value(QStringLiteral("lastTakeDir")).toString(), takeFilter());
    if (paths.isEmpty())
        return false;
    settings.setValue(QStringLiteral("lastTakeDir"), QFileInfo(paths.first()).absolutePath());
    return openTakes(paths);
}

bool DocumentController::openProjectDialog()
{
    if (!maybeSave())
        return false;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        mDialogParent, tr("Open Project"), settings.value(QStringLiteral("lastProjectDir")).toString(),
        projectFilter());
    if (path.isEmpty())
        return false;
    settings.setValue(QStringLiteral("lastProjectDir"), QFileInfo(path).absolutePath());
    return openProject(path);
}

bool DocumentController::openTakes(const QStringList &paths)
{
    const OpenBatch batch(this);
    bool any = false;
    MotionDocument *last = nullptr;
    for (const QString &p : paths) {
        const QString path = QFileInfo(p).absoluteFilePath();
        if (const int existing = mProject->indexOfSource(path); existing >= 0)
            last = mProject->take(existing); // shown again if nothing new comes of the file
        // One take per animation of the file (FBX, glTF and Collada may hold several); those
        // already in the project are not read again.
        QSet<int> present; // gathered here: the worker must not touch the project
        for (const MotionDocument *doc : mProject->takes())
            if (doc->source().absolutePath == path)
                present.insert(doc->source().animation);
        const auto wanted = [present](int animation) { return !present.contains(animation); };
        std::vector<TakeData> takes;
        LoadError error;
        bool cancelled = false;
        const DetectionParams params = Preferences::instance().newTakeParams(); // read here, not on the worker
        // A take added to a saved project gets its feature cache now: analysed once.
        const QString cacheDir = mProject->path().isEmpty() ? QString() : featureCacheDir(mProject->path(), cacheLocationSetting());
        const bool ok = BackgroundTask::run(
            mDialogParent, tr("Reading %1\u2026").arg(QFileInfo(path).fileName()),
            [&](const ProgressCallback &progress) {
                if (!loadNewTakes(path, takes, error, true, progress, params, std::nullopt, wanted))
                    return false;
                if (!cacheDir.isEmpty())
                    for (const TakeData &data : takes)
                        writeTakeCache(cacheFilePath(cacheDir, data.source.sha256, cacheKeyOf(data)), data, nullptr);
                return true;
            },
            &cancelled);
        if (cancelled || error.cancelled) {
            emit statusMessage(tr("Loading %1 was cancelled").arg(QFileInfo(path).fileName()));
            break;
        }
        if (!ok) {
            reportOpenFailure({path, tr("Cannot Open Take"), error.toString()});
            continue;
        }
        MotionDocument *firstOfFile = nullptr; // shown: a file's first animation, not its last
        for (TakeData &data : takes) {
            const QStringList warnings = data.take.warnings;
            const QString featureMessage = data.featureMessage;
            data.name = mProject->uniqueTakeName(data.name, data.source.absolutePath);
            const QString name = data.name;
            MotionDocument *doc = mProject->take(mProject->addTake(std::move(data)));
            if (!firstOfFile)
                firstOfFile = doc;
            any = true;
            emit takeOpened(doc);
            if (!featureMessage.isEmpty())
                reportOpenFailure({path, tr("Bone Map Incomplete"),
                                   tr("%1: %2").arg(takes.size() > 1 ? name : QDir::toNativeSeparators(path), featureMessage), true});
            else if (!warnings.isEmpty())
                emit statusMessage(warnings.join(QLatin1Char(' ')));
        }
        if (firstOfFile) {
            last = firstOfFile;
            addRecent(path);
            if (takes.size() > 1)
                emit statusMessage(tr("%1 holds %n animation(s); each is a take of its own", nullptr, int(takes.size()))
                                       .arg(QFileInfo(path).fileName()));
        }
    }
    if (last)
        setCurrentDocument(last);
    return any || last;
}

bool DocumentController::openProject(const QString &p)
{
    const QString path = QFileInfo(p).absoluteFilePath();
    Access access = Access::Owner;
    // The new project's lock replaces the open one's only once it has opened: a file that
    // fails to open leaves the open project locked and holds no lock of its own.
    const bool alreadyLocked = mLock && mLock->projectPath() == path;
    std::unique_ptr<ProjectLock> lock;
    if (!alreadyLocked && !lockProject(path, lock, access)) {
        emit statusMessage(tr("Opening the project was cancelled"));
        return false;
    }
    // From the feature caches: the project file and a header per take, no motion (TakeLoader
    // reads a take's motion when it is shown and analyses the takes without a cache).
    CachedProject cache;
    LoadError error;
    bool cancelled = false;
    ProjectCacheOptions cacheOptions;
    cacheOptions.location = cacheLocationSetting();
    QStringList notes;
    cacheOptions.log = [&notes](const QString &n) { notes << n; };
    // The file read ahead (the command line's project) is this read when it is the same file
    // and cache: the window was built while it ran. Any other open drops it.
    std::unique_ptr<ProjectPrefetch> prefetch = std::move(mPrefetch);
    if (prefetch && !prefetch->matches(path, cacheOptions.location))
        prefetch.reset();
    const bool ok = BackgroundTask::run(
        mDialogParent, tr("Opening %1\u2026").arg(QFileInfo(path).fileName()),
        [&](const ProgressCallback &) {
            return prefetch ? prefetch->take(cache, error, notes) : openCachedProject(path, cacheOptions, cache, error);
        },
        &cancelled);
    prefetch.reset();
    for (const QString &n : std::as_const(notes))
        qInfo("%s", qPrintable(n));
    if (cancelled || error.cancelled) {
        emit statusMessage(tr("Opening the project was cancelled"));
        return false;
    }
    if (!ok) {
        lock.reset(); // not even while the message is up: the file did not open
        reportOpenFailure({path, tr("Cannot Open Project"), error.toString()});
        return false;
    }
    QStringList warnings = cache.loaded.warnings;
    // What to do about missing files is said once, after the list of them.
    if (const int missing = missingSourceCount(cache.loaded.data.takes))
        warnings << QString() << tr("Take \u25b8 Locate Source File\u2026 points a take to the file it should use now "
                       "(%n take(s) without a source file).", nullptr, missing);
    setCurrentDocument(nullptr);
    mLoader->clear();
    // With every take cached the takes' values move into the documents (a copy of a large
    // library is time on the way to a usable window and holds its memory twice: the loader
    // then needs only the project's path); takes still to analyse are read from the cache's
    // copy.
    if (cache.pending.empty()) {
        LoadedProject loaded = std::move(cache.loaded);
        cache.loaded.path = loaded.path;
        applyLoadedProject(*mProject, std::move(loaded));
    } else {
        applyLoadedProject(*mProject, cache.loaded);
    }
    mLoader->adoptCache(std::move(cache));
    if (!alreadyLocked)
        adoptLock(std::move(lock));
    setAccess(path, access);
    if (mReadOnly)
        emit statusMessage(tr("%1 is open in another window: opened read-only").arg(QFileInfo(path).fileName()));
    addRecent(path);
    emit projectReplaced();
    setCurrentDocument(mProject->take(0));
    if (!warnings.isEmpty())
        reportOpenFailure({path, tr("Project Opened With Warnings"), warnings.join(QLatin1Char('\n')), true});
    return true;
}

bool DocumentController::openPaths(const QStringList &paths)
{
    const OpenBatch batch(this);
    QStringList takes;
    QStringList order; // the paths with each folder's takes in its place: the failures are listed in this order
    bool ok = false;
    for (const QString &p : paths) {
        order << p;
        if (isProjectPath(p)) {
            if (maybeSave())
                ok = openProject(p) || ok;
        } else if (isTakePath(p)) {
            takes << p;
        } else if (QFileInfo(p).isDir()) {
            // A folder stands for every take below it, as for `mocapcut-cli project add`: a
            // library is a folder of folders, which the file dialog cannot select at once.
            const QStringList found = takeFilesBelow(p);
            if (found.isEmpty())
                reportOpenFailure({p, tr("Cannot Open Folder"),
                                   tr("%1: no take in this folder or below it (%2)").arg(QDir::toNativeSeparators(p), takeFormatNames())});
            takes << found;
            order << found;
        } else {
            reportOpenFailure({p, tr("Cannot Open File"),
                               tr("%1: not a take (%2) or a MocapCut project").arg(QDir::toNativeSeparators(p), takeFormatNames())});
        }
    }
    if (!takes.isEmpty())
        ok = openTakes(takes) || ok;
    mOpenFailures.orderBy(order);
    return ok;
}

bool DocumentController::save()
{
    if (mProject->path().isEmpty() || mReadOnly)
        return saveAs();
    return saveTo(mProject->path());
}

bool DocumentController::saveAs()
{
    if (!mInteractive) {
        showError(tr("Cannot Save Project"), tr("Choose a file name with Save As."));
        return false;
    }
    const QString path = QFileDialog::getSaveFileName(mDialogParent, tr("Save Project As"), proposedSavePath(),
                                                      projectFilter());
    if (path.isEmpty())
        return false;
    QString file = path;
    if (QFileInfo(file).suffix().isEmpty())
        file += QLatin1Char('.') + ProjectFormat::suffix();
    return saveTo(file, true); // the file dialog asked before replacing an existing file
}

bool DocumentController::saveTo(const QString &path, bool overwriteChanged)
{
    QString error;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (mReadOnly && absolute == mProject->path()) {
        showError(tr("Cannot Save Project"),
                  tr("%1 is open read-only because another MocapCut window has it open; save it under another name.")
                      .arg(QDir::toNativeSeparators(absolute)));
        return false;
    }
    std::unique_ptr<ProjectLock> lock;
    if (!(mLock && mLock->projectPath() == absolute)) {
        // Saving to another file: that file is ours once saved (unless another window has it).
        lock = std::make_unique<ProjectLock>(absolute);
        if (lock->tryLock() == ProjectLock::Result::HeldByOther && absolute != mSharedPath) {
            showError(tr("Cannot Save Project"),
                      tr("%1 is open in another MocapCut window; close it there or choose another name.")
                          .arg(QDir::toNativeSeparators(absolute)));
            return false;
        }
    }
    if (!saveProject(*mProject, path, &error, overwriteChanged)) {
        showError(tr("Cannot Save Project"), error);
        return false; // the project stays where it was, and so does its lock
    }
    if (lock && lock->isLocked()) {
        adoptLock(std::move(lock));
        mSharedPath.clear(); // the other window let go: this one holds the project now
    }
    if (mReadOnly) {
        mReadOnly = false;
        emit readOnlyChanged(false);
    }
    addRecent(path);
    QSettings().setValue(QStringLiteral("lastProjectDir"), QFileInfo(path).absolutePath());
    emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

QStringList DocumentController::recentFiles() const
{
    return QSettings().value(QLatin1String(kRecentKey)).toStringList();
}

void DocumentController::addRecent(const QString &path)
{
    QSettings settings;
    QStringList list = settings.value(QLatin1String(kRecentKey)).toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    settings.setValue(QLatin1String(kRecentKey), list);
    emit recentFilesChanged();
}

void DocumentController::clearRecentFiles()
{
    QSettings().remove(QLatin1String(kRecentKey));
    emit recentFilesChanged();
}

void DocumentController::applyAutosaveSettings()
{
    const int minutes = Preferences::instance().autosaveMinutes();
    if (minutes > 0)
        mAutosave->setInterval(minutes * 60 * 1000);
    mAutosave->setEnabled(minutes > 0);
}

void DocumentController::offerRecovery()
{
    if (!mInteractive)
        return;
    const QList<RecoveryInfo> recoveries = AutosaveManager::findRecoveries();
    for (const RecoveryInfo &info : recoveries) {
        if (info.pid == QCoreApplication::applicationPid())
            continue;
        QMessageBox *box = createRecoveryQuestion(mDialogParent, info);
        const auto answer = static_cast<QMessageBox::StandardButton>(box->exec());
        delete box;
        if (answer == QMessageBox::Ignore)
            continue; // ask again next time
        if (answer == QMessageBox::Yes) {
            if (recover(info))
                break;
            continue; // not recovered: the file stays for next time
        }
        AutosaveManager::removeRecovery(info);
        break;
    }
}

bool DocumentController::recover(const RecoveryInfo &info)
{
    // The recovered project is open from now on: it is locked as Open Project locks it.
    std::unique_ptr<ProjectLock> lock;
    Access access = Access::Owner;
    if (!info.projectPath.isEmpty() && !lockProject(info.projectPath, lock, access))
        return false;
    LoadError error;
    setCurrentDocument(nullptr);
    if (!AutosaveManager::restore(info, *mProject, error)) {
        lock.reset();
        showError(tr("Cannot Recover"), error.toString());
        return false;
    }
    adoptLock(std::move(lock));
    setAccess(info.projectPath, access);
    emit projectReplaced();
    setCurrentDocument(mProject->take(0));
    return true;
}

QMessageBox *DocumentController::createRecoveryQuestion(QWidget *parent, const RecoveryInfo &info)
{
    const QString savedAt = QLocale().toString(info.savedAt.toLocalTime(), QLocale::ShortFormat);
    // An untitled project is a sentence of its own, not "an untitled project" put in for the
    // path: the Chinese spaces that set a path apart fell between Han characters around it.
    const QString question =
        info.projectPath.isEmpty()
            ? tr("MocapCut found unsaved work of an untitled project (%n take(s), autosaved %1). Recover it?", nullptr, info.takeCount)
                  .arg(savedAt)
            : tr("MocapCut found unsaved work from %1 (%n take(s), autosaved %2). Recover it?", nullptr, info.takeCount)
                  .arg(QDir::toNativeSeparators(info.projectPath), savedAt);
    auto *box = new QMessageBox(QMessageBox::Question, tr("Recover Unsaved Work"), question,
                                QMessageBox::Yes | QMessageBox::No | QMessageBox::Ignore, parent);
    box->setObjectName(QStringLiteral("recoveryQuestion"));
    box->button(QMessageBox::Yes)->setText(tr("&Recover"));
    box->button(QMessageBox::No)->setText(tr("&Delete Recovered Work"));
    box->button(QMessageBox::Ignore)->setText(tr("Decide &Later"));
    box->setInformativeText(
        tr("Recover opens the work as it was when it was autosaved; save it to keep it.\n"
           "Delete Recovered Work throws the autosaved copy away; your project file stays as you last saved it.\n"
           "Decide Later keeps the autosaved copy and asks again the next time MocapCut starts."));
    box->setDefaultButton(QMessageBox::Yes);
    return box;
}

QString DocumentController::proposedSavePath() const
{
    if (!mProject->path().isEmpty()) {
        if (!mReadOnly)
            return mProject->path();
        // Read-only: another window has the file, so propose a sibling.
        const QFileInfo info(mProject->path());
        return info.dir().filePath(tr("%1 copy", "file name proposed when saving a read-only project elsewhere")
                                       .arg(info.completeBaseName())
                                   + QLatin1Char('.') + ProjectFormat::suffix());
    }
    // The folder projects were last saved in, else Documents, else the take's folder when it
    // can be written (samples and shared libraries often cannot), else home: never the
    // process's working folder, where a file dialog given a folder that does not exist starts.
    QStringList folders{QSettings().value(QStringLiteral("lastProjectDir")).toString(),
                        QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)};
    if (mProject->takeCount() > 0 && !mProject->take(0)->source().absolutePath.isEmpty()) {
        const QString takeDir = QFileInfo(mProject->take(0)->source().absolutePath).absolutePath();
        if (QFileInfo(takeDir).isWritable())
            folders << takeDir;
    }
    folders << QDir::homePath();
    QString dir = QDir::homePath();
    for (const QString &f : std::as_const(folders))
        if (!f.isEmpty() && QFileInfo(f).isDir()) {
            dir = f;
            break;
        }
    const QString name = mProject->takeCount() > 0 ? mProject->take(0)->name() : tr("untitled");
    return QDir(dir).filePath(name + QLatin1Char('.') + ProjectFormat::suffix());
}

QString DocumentController::askExportFolder()
{
    QSettings settings;
    // The folder clips were last exported to, else the project's, else Documents, else home:
    // never the process's working folder (often the raw takes' folder, kept read-only in studios).
    QString start;
    for (const QString &f : {settings.value(QStringLiteral("lastExportDir")).toString(),
                             mProject->path().isEmpty() ? QString() : QFileInfo(mProject->path()).absolutePath(),
                             QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation), QDir::homePath()})
        if (!f.isEmpty() && QFileInfo(f).isDir()) {
            start = f;
            break;
        }
    ExportFolderDialog dialog(mDialogParent, tr("Export Clips To"), start);
    if (dialog.exec() != QDialog::Accepted)
        return QString();
    const QString dir = dialog.folder();
    if (!dir.isEmpty())
        settings.setValue(QStringLiteral("lastExportDir"), dir);
    return dir;
}

bool DocumentController::confirmOverwrite(const QString &folder, const QStringList &files)
{
    if (mOverwriteQuestion)
        return mOverwriteQuestion(folder, files);
    if (!mInteractive)
        return false;
    constexpr int kShown = 8;
    QStringList shown = files.mid(0, kShown);
    if (files.size() > kShown)
        shown << tr("\u2026 and %n more", nullptr, int(files.size() - kShown));
    QMessageBox box(QMessageBox::Question, tr("Replace Files?"),
                    tr("The folder %1 already holds %n file(s) this export would write. Replace them?", nullptr, int(files.size()))
                        .arg(QDir::toNativeSeparators(folder)),
                    QMessageBox::NoButton, mDialogParent);
    box.setInformativeText(shown.join(QLatin1Char('\n')) + QLatin1String("\n\n")
                           + tr("manifest.json is merged, not replaced: clips it lists from other exports stay listed."));
    QPushButton *replace = box.addButton(tr("&Replace"), QMessageBox::DestructiveRole);
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    return box.clickedButton() == replace;
}

bool DocumentController::runExport(const QString &outDir, ExportOptions options, const ExportJob &job, ExportResult &result)
{
    for (;;) {
        BackgroundTask::run(mDialogParent, tr("Exporting clips\u2026"), [&](const ProgressCallback &progress) {
            // Take by take: the progress bar follows the takes written, and Cancel stops after the current one.
            result = job(options, [&progress](int done, int total) { return progress(done, total); });
            return result.ok();
        });
        if (result.conflicts.isEmpty() || options.overwrite)
            break;
        if (!confirmOverwrite(outDir, result.conflicts)) {
            emit statusMessage(tr("Nothing exported: the folder already holds those files"));
            return false;
        }
        options.overwrite = true;
    }
    if (!result.ok()) {
        showError(tr("Export Failed"), result.error);
        return false;
    }
    if (result.cancelled) {
        emit statusMessage(tr("Export cancelled: %n clip(s) written to %1 before it stopped", nullptr, int(result.clips.size()))
                               .arg(QDir::toNativeSeparators(outDir)));
        return false;
    }
    return true;
}

bool DocumentController::exportClipsDialog()
{
    if (!mCurrent)
        return false;
    ExportFormatDialog format(true, mDialogParent);
    int clips = 0;
    for (int i = 0; i < mCurrent->clipCount(); ++i)
        clips += mCurrent->clip(i).excluded ? 0 : 1;
    format.setSubject(tr("Exports %n clip(s) of %1 (clips marked Exclude are left out).", nullptr, clips).arg(mCurrent->name()));
    if (format.exec() != QDialog::Accepted)
        return false;
    const QString dir = askExportFolder();
    return !dir.isEmpty() && exportClips(dir);
}

bool DocumentController::exportProjectDialog()
{
    if (mProject->takeCount() == 0)
        return false;
    ExportFormatDialog format(true, mDialogParent);
    int curated = 0;
    for (const MotionDocument *d : mProject->takes())
        curated += curationStateOf(d->data()) == CurationState::Curated ? 1 : 0;
    const int total = mProject->takeCount();
    const QString all = tr("Exports the clips of every take of the project (%n take(s)).", nullptr, total);
    format.setSubject(curated == total ? all
                                       : tr("%1 %n of them not curated yet: their clips are cut where their cuts stand now, candidates included.",
                                            nullptr, total - curated)
                                             .arg(all));
    format.offerCuratedOnly(curated, total);
    if (format.exec() != QDialog::Accepted)
        return false;
    const QString dir = askExportFolder();
    return !dir.isEmpty() && exportProject(dir, format.curatedOnly());
}

bool DocumentController::exportClipDialog(int clipIndex)
{
    if (!mCurrent || clipIndex < 0 || clipIndex >= mCurrent->clipCount()) {
        emit statusMessage(tr("Select a clip to export first"));
        return false;
    }
    ExportFormatDialog format(false, mDialogParent);
    const Clip clip = mCurrent->clip(clipIndex);
    format.setSubject(tr("Exports clip %1 of %2 (frames %3\u2013%4).").arg(clipIndex + 1).arg(mCurrent->name()).arg(clip.first).arg(clip.last));
    if (format.exec() != QDialog::Accepted)
        return false;
    const QString dir = askExportFolder();
    return !dir.isEmpty() && exportClip(clipIndex, dir);
}

bool DocumentController::exportClips(const QString &outDir)
{
    if (mCurrent)
        mLoader->waitForLoad(mCurrent); // shown a moment ago: its motion may be on its way
    if (!mCurrent || mCurrent->motion().frameCount() == 0) {
        showError(tr("Cannot Export"), tr("The take's motion is not loaded (source missing)."));
        return false;
    }
    ExportResult result;
    const MotionDocument *doc = mCurrent;
    const TakeLoader::Hold hold(mLoader); // no take changes while the worker reads it
    if (!runExport(outDir, Preferences::instance().exportOptions(),
                   [&](const ExportOptions &options, const ExportProgress &) { return exportDocument(*doc, outDir, options); }, result))
        return false;
    emit statusMessage(tr("Exported %n clip(s) to %1", nullptr, int(result.clips.size()))
                           .arg(QDir::toNativeSeparators(outDir)));
    return true;
}

bool DocumentController::exportProject(const QString &outDir, bool curatedOnly)
{
    if (mProject->takeCount() == 0)
        return false;
    ExportResult result;
    const Project *project = mProject;
    // Takes not shown are read for the export on the worker, one at a time, and dropped again;
    // none of the project's takes changes meanwhile.
    const TakeLoader::Hold hold(mLoader);
    if (!runExport(outDir, Preferences::instance().exportOptions(),
                   [&](const ExportOptions &options, const ExportProgress &progress) {
                       return mocapcut::exportProject(*project, outDir, options, progress, curatedOnly ? [](const MotionDocument &d) {
                           return curationStateOf(d.data()) == CurationState::Curated;
                       } : std::function<bool(const MotionDocument &)>());
                   },
                   result))
        return false;
    int takes = 0; // the takes exported: every one, or the curated ones, but those skipped
    for (const MotionDocument *d : mProject->takes())
        takes += !curatedOnly || curationStateOf(d->data()) == CurationState::Curated ? 1 : 0;
    takes -= int(result.skipped.size());
    //: %1 is "N clips", %2 "M takes", %3 the folder
    emit statusMessage(tr("Exported %1 of %2 to %3")
                           .arg(tr("%n clip(s)", nullptr, int(result.clips.size())), tr("%n take(s)", nullptr, takes),
                                QDir::toNativeSeparators(outDir)));
    reportSkippedTakes(result.skipped);
    return true;
}

bool DocumentController::exportLibraryClipsDialog(const std::vector<LibraryClip> &clips)
{
    if (clips.empty())
        return false;
    ExportFormatDialog format(true, mDialogParent);
    if (format.exec() != QDialog::Accepted)
        return false;
    const QString dir = askExportFolder();
    return !dir.isEmpty() && exportLibraryClips(clips, dir);
}

bool DocumentController::exportLibraryClips(const std::vector<LibraryClip> &clips, const QString &outDir)
{
    if (clips.empty())
        return false;
    ExportResult result;
    const Project *project = mProject;
    // As the project's export: takes not shown are read on the worker one at a time.
    const TakeLoader::Hold hold(mLoader);
    if (!runExport(outDir, Preferences::instance().exportOptions(),
                   [&](const ExportOptions &options, const ExportProgress &progress) {
                       return mocapcut::exportLibraryClips(*project, clips, outDir, options, progress);
                   },
                   result))
        return false;
    emit statusMessage(tr("Exported %n clip(s) to %1", nullptr, int(result.clips.size())).arg(QDir::toNativeSeparators(outDir)));
    reportSkippedTakes(result.skipped);
    return true;
}

void DocumentController::reportSkippedTakes(const QStringList &skipped)
{
    if (skipped.isEmpty())
        return;
    constexpr qsizetype kNamesShown = 10;
    QString names = skipped.mid(0, kNamesShown).join(QLatin1Char('\n'));
    if (skipped.size() > kNamesShown)
        names += QLatin1Char('\n') + tr("\u2026 and %n more", "takes not exported", int(skipped.size() - kNamesShown));
    showError(tr("Some Takes Were Not Exported"),
              tr("The source files of %n take(s) are missing, so their clips were not exported; the other takes' clips were:\n%1",
                 nullptr, int(skipped.size()))
                  .arg(names));
}

bool DocumentController::exportClip(int clipIndex, const QString &outDir)
{
    if (mCurrent)
        mLoader->waitForLoad(mCurrent);
    if (!mCurrent || mCurrent->motion().frameCount() == 0 || clipIndex < 0 || clipIndex >= mCurrent->clipCount())
        return false;
    const Clip clip = mCurrent->clip(clipIndex);
    const MotionDocument *doc = mCurrent;
    ExportResult result;
    ExportOptions single = Preferences::instance().exportOptions();
    single.oneFilePerTake = false; // one clip: its own file
    const TakeLoader::Hold hold(mLoader);
    if (!runExport(outDir, single, [&](const ExportOptions &options, const ExportProgress &) {
            return ClipExporter::exportClip(doc->take(), doc->name(), clip, outDir, options);
        }, result))
        return false;
    emit statusMessage(tr("Exported clip %1 to %2")
                           .arg(clipIndex + 1)
                           .arg(QDir::toNativeSeparators(outDir + QLatin1Char('/')
                                                         + (result.clips.isEmpty() ? QString() : result.clips.first().file))));
    return true;
}

} // namespace mocapcut
