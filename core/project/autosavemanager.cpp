// SPDX-License-Identifier: GPL-3.0-or-later
#include "autosavemanager.h"

#include "project/autosavesession.h"
#include "document/motiondocument.h"

#include "io/projectwriter.h"
#include "document/project.h"
#include "project/projectio.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>
#include <algorithm>

namespace mocapcut {

namespace {
QString &recoveryDirOverride()
{
    static QString dir;
    return dir;
}
const char *kSuffix = ".mocapcut-recovery";

/**
 * Moves the recovery file from to to, recording this process as its writer, so that no other
 * MocapCut offers it while this one runs. A file that cannot be rewritten is moved as it is.
 */
void claimRecovery(const QString &from, const QString &to)
{
    QJsonObject root;
    if (QFile in(from); isRegularFile(from) && in.open(QIODevice::ReadOnly))
        root = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject recovery = root.value(QStringLiteral("recovery")).toObject();
    recovery.insert(QStringLiteral("pid"), QCoreApplication::applicationPid());
    root.insert(QStringLiteral("recovery"), recovery);
    const QByteArray json = QJsonDocument(root).toJson(QJsonDocument::Compact);
    QSaveFile out(to);
    if (root.contains(QStringLiteral("takes")) && out.open(QIODevice::WriteOnly) && out.write(json) == json.size() && out.commit()) {
        QFile::remove(from);
        return;
    }
    QFile::remove(to);
    QFile::rename(from, to);
}
}

AutosaveManager::AutosaveManager(Project *project, QObject *parent)
    : QObject(parent), mProject(project)
{
    mIntervalTimer.setInterval(60 * 1000);
    mQuietTimer.setInterval(5 * 1000);
    mQuietTimer.setSingleShot(true);
    connect(&mIntervalTimer, &QTimer::timeout, this, [this] {
        if (mDirty)
            saveNow();
    });
    connect(&mQuietTimer, &QTimer::timeout, this, [this] { saveNow(); });
    mIntervalTimer.start();
    mCurrentFile = recoveryFile();
    watchProject();
}

AutosaveManager::~AutosaveManager() = default;

void AutosaveManager::setInterval(int ms)
{
    mIntervalTimer.setInterval(ms);
}

void AutosaveManager::setQuietPeriod(int ms)
{
    mQuietTimer.setInterval(ms);
}

void AutosaveManager::setEnabled(bool enabled)
{
    mEnabled = enabled;
    if (enabled) {
        mIntervalTimer.start();
    } else {
        mIntervalTimer.stop();
        mQuietTimer.stop();
    }
}

void AutosaveManager::watchProject()
{
    if (!mProject)
        return;
    // Every take's edits (its undo stack moving) and reloads through one connection.
    connect(mProject, &Project::takeChanged, this, [this](MotionDocument *, TakeChange change) {
        if (change == TakeChange::History || change == TakeChange::Reset)
            onEdited();
    });
    connect(mProject, &Project::takeAdded, this, &AutosaveManager::onEdited);
    connect(mProject, &Project::takeRemoved, this, &AutosaveManager::onEdited);
    connect(mProject, &Project::modifiedChanged, this, &AutosaveManager::onModifiedChanged);
    connect(mProject, &Project::pathChanged, this, &AutosaveManager::onPathChanged);
}

void AutosaveManager::onEdited()
{
    if (!mProject || !mProject->isModified())
        return;
    mDirty = true;
    if (mEnabled)
        mQuietTimer.start();  // restarts: writes once the user pauses
}

void AutosaveManager::onModifiedChanged(bool modified)
{
    if (!modified) {
        // Saved (or everything undone to the saved state): the user's file is the truth.
        mQuietTimer.stop();
        mDirty = false;
        discard();
    }
}

void AutosaveManager::onPathChanged()
{
    const QString next = recoveryFile();
    if (next != mCurrentFile) {
        QFile::remove(mCurrentFile);
        mCurrentFile = next;
    }
}

QString AutosaveManager::recoveryDirectory()
{
    if (!recoveryDirOverride().isEmpty())
        return recoveryDirOverride();
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

void AutosaveManager::setRecoveryDirectory(const QString &dir)
{
    recoveryDirOverride() = dir;
}

QString AutosaveManager::recoveryFileFor(const QString &projectPath, qint64 pid)
{
    // One file per process: two windows on one project (read-only, or opened anyway) each keep
    // their own work, and neither replaces or deletes the other's.
    const QByteArray project = projectPath.isEmpty() ? QByteArray("untitled") : QDir::cleanPath(projectPath).toUtf8();
    const QByteArray key = project + '-' + QByteArray::number(pid);
    const QByteArray hash = QCryptographicHash::hash(key, QCryptographicHash::Sha1).toHex();
    return recoveryDirectory() + QLatin1Char('/') + QString::fromLatin1(hash) + QLatin1String(kSuffix);
}

QString AutosaveManager::recoveryFile() const
{
    return recoveryFileFor(mProject ? mProject->path() : QString(), QCoreApplication::applicationPid());
}

bool AutosaveManager::saveNow()
{
    if (!mProject || !mProject->isModified())
        return true;
    const QString path = recoveryFile();
    mCurrentFile = path;
    if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
        mLastError = tr("Cannot create the recovery folder %1.").arg(QDir::toNativeSeparators(QFileInfo(path).absolutePath()));
        emit failed(mLastError);
        return false;
    }
    AutosaveSession::holdForThisProcess(recoveryDirectory()); // before the file: it says the writer lives
    // No project directory: every source is written with its absolute path only.
    QJsonObject root = ProjectWriter::toJson(projectContent(*mProject), QString());
    QJsonObject recovery;
    recovery.insert(QStringLiteral("projectPath"), mProject->path());
    recovery.insert(QStringLiteral("savedAt"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    recovery.insert(QStringLiteral("pid"), QCoreApplication::applicationPid());
    const FileStamp stamp = mProject->diskStamp();
    if (stamp.size >= 0) {
        recovery.insert(QStringLiteral("projectSize"), static_cast<double>(stamp.size));
        recovery.insert(QStringLiteral("projectModifiedMs"), static_cast<double>(stamp.modifiedMs));
    }
    root.insert(QStringLiteral("recovery"), recovery);
    QSaveFile file(path);
    const QByteArray json = QJsonDocument(root).toJson(QJsonDocument::Compact);
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
        mLastError = tr("Cannot write the recovery file %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        emit failed(mLastError);
        return false;
    }
    mDirty = false;
    emit saved(path);
    return true;
}

void AutosaveManager::discard()
{
    QFile::remove(mCurrentFile);
    if (mCurrentFile != recoveryFile())
        QFile::remove(recoveryFile());
}

QList<RecoveryInfo> AutosaveManager::findRecoveries()
{
    QList<RecoveryInfo> out;
    const QDir dir(recoveryDirectory());
    const QStringList files = dir.entryList({QStringLiteral("*") + QLatin1String(kSuffix)}, QDir::Files);
    for (const QString &name : files) {
        QFile f(dir.absoluteFilePath(name));
        if (!isRegularFile(f.fileName()) || !f.open(QIODevice::ReadOnly))
            continue;
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        const QJsonObject rec = root.value(QStringLiteral("recovery")).toObject();
        if (rec.isEmpty())
            continue;
        RecoveryInfo info;
        info.recoveryFile = f.fileName();
        info.projectPath = rec.value(QStringLiteral("projectPath")).toString();
        info.savedAt = QDateTime::fromString(rec.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
        info.pid = static_cast<qint64>(rec.value(QStringLiteral("pid")).toDouble());
        if (rec.contains(QStringLiteral("projectSize"))) {
            info.projectStamp.size = static_cast<qint64>(rec.value(QStringLiteral("projectSize")).toDouble());
            info.projectStamp.modifiedMs = static_cast<qint64>(rec.value(QStringLiteral("projectModifiedMs")).toDouble(-1));
        }
        info.takeCount = static_cast<int>(root.value(QStringLiteral("takes")).toArray().size());
        // A running MocapCut's safety net is not ours to offer or delete.
        if (info.pid == QCoreApplication::applicationPid() || AutosaveSession::isWriterRunning(dir.absolutePath(), info.pid))
            continue;
        out.append(info);
    }
    std::sort(out.begin(), out.end(), [](const RecoveryInfo &a, const RecoveryInfo &b) { return a.savedAt > b.savedAt; });
    return out;
}

bool AutosaveManager::restore(const RecoveryInfo &info, Project &project, LoadError &error)
{
    LoadedProject loaded;
    if (!loadProject(info.recoveryFile, loaded, error))
        return false;
    loaded.path = info.projectPath;
    // A recovery is named after the process that wrote it; hand it to this process so its
    // AutosaveManager replaces it and removes it after a save, and other windows leave it alone.
    AutosaveSession::holdForThisProcess(recoveryDirectory());
    const QString mine = recoveryFileFor(info.projectPath, QCoreApplication::applicationPid());
    if (mine != info.recoveryFile)
        claimRecovery(info.recoveryFile, mine);
    applyLoadedProject(project, std::move(loaded), false);
    // The file as the crashed session knew it: if a program changed it since, saving the
    // recovered work over it is refused (Save As keeps both), as it would have been there.
    if (info.projectStamp.size >= 0)
        project.setDiskStamp(info.projectStamp);
    // Every take came from the recovery, not from the project file: all are unsaved.
    for (MotionDocument *doc : project.takes())
        doc->markModified();
    return true;
}

bool AutosaveManager::removeRecovery(const RecoveryInfo &info)
{
    return QFile::remove(info.recoveryFile);
}

} // namespace mocapcut
