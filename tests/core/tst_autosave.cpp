// SPDX-License-Identifier: GPL-3.0-or-later
#include "project/autosavemanager.h"
#include "project/autosavesession.h"
#include "document/project.h"
#include "documenttesthelpers.h"
#include "io/projectwriter.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {
/** Rewrites the "recovery" object's pid of a recovery file, as if that process had written it. */
bool setWriterPid(const QString &recoveryFile, qint64 pid)
{
    QJsonObject root = QJsonDocument::fromJson(fileBytes(recoveryFile)).object();
    QJsonObject rec = root.value(QStringLiteral("recovery")).toObject();
    rec.insert(QStringLiteral("pid"), pid);
    root.insert(QStringLiteral("recovery"), rec);
    QFile f(recoveryFile);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(QJsonDocument(root).toJson()) > 0;
}

/** The sample take in a new project saved at path, with its autosave: how every crash test starts. */
bool startSavedProject(const QString &take, const QString &path, Project *&project, AutosaveManager *&autosave)
{
    project = new Project;
    TakeData d;
    LoadError error;
    QString why;
    if (!loadNewTake(take, d, error))
        return false;
    project->addTake(std::move(d));
    if (!saveProject(*project, path, &why))
        return false;
    autosave = new AutosaveManager(project);
    return true;
}

/** "Crash": the autosave goes without discard(), so its recovery file stays as a crash leaves it. */
void abandonAutosave(Project *project, AutosaveManager *autosave)
{
    autosave->setEnabled(false);
    autosave->disconnect();
    project->disconnect(autosave);
    delete autosave;
}

/**
 * The session lock another running process (pid, program name) would hold: a QLockFile's
 * own content (so host and boot ids are right) with that process's pid and name.
 */
bool writeSessionLockOf(const QString &recoveryDir, qint64 pid, const QByteArray &program)
{
    const QString path = AutosaveSession::lockPathFor(recoveryDir, pid);
    QByteArray content;
    {
        QLockFile model(path + QStringLiteral(".model"));
        if (!model.tryLock(0))
            return false;
        content = fileBytes(path + QStringLiteral(".model"));
    }
    QList<QByteArray> lines = content.split('\n');
    if (lines.size() < 3)
        return false;
    lines[0] = QByteArray::number(pid);
    lines[1] = program;
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(lines.join('\n')) > 0;
}
}

class TestAutosave : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mRecovery;
    QTemporaryDir mWork;
    QString mTake;

private slots:
    void initTestCase()
    {
        QVERIFY(mRecovery.isValid());
        AutosaveManager::setRecoveryDirectory(mRecovery.path());
        mTake = mWork.filePath(QStringLiteral("13_29.bvh"));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), mTake));
    }
    void cleanup()
    {
        QDir(mRecovery.path()).removeRecursively();
        QDir().mkpath(mRecovery.path());
    }

    void writesAfterQuietPeriodNeverTheUserFile()
    {
        Project project;
        TakeData d;
        LoadError error;
        QVERIFY(loadNewTake(mTake, d, error));
        project.addTake(std::move(d));
        const QString projectPath = mWork.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY(saveProject(project, projectPath, &why));
        const QByteArray saved = fileBytes(projectPath);

        AutosaveManager autosave(&project);
        autosave.setQuietPeriod(50);
        QSignalSpy spy(&autosave, &AutosaveManager::saved);
        QVERIFY(!QFile::exists(autosave.recoveryFile()));
        QVERIFY(project.take(0)->insertCut(17).ok());
        QVERIFY(project.take(0)->setClipLabel(0, QStringLiteral("before")).ok());
        QVERIFY(spy.wait(2000));
        QCOMPARE(spy.count(), 1);  // two quick edits, one write
        QCOMPARE(spy.at(0).at(0).toString(), autosave.recoveryFile());
        QVERIFY(autosave.recoveryFile().startsWith(mRecovery.path()));
        QVERIFY(QFile::exists(autosave.recoveryFile()));
        QCOMPARE(fileBytes(projectPath), saved);  // the user's file is untouched

        // a clean save removes the recovery
        QVERIFY(saveProject(project, projectPath, &why));
        QVERIFY(!QFile::exists(autosave.recoveryFile()));
        // undoing back to the saved state counts as clean too
        QVERIFY(project.take(0)->insertCut(23).ok());
        QVERIFY(autosave.saveNow());
        QVERIFY(QFile::exists(autosave.recoveryFile()));
        project.take(0)->undoStack()->undo();
        QVERIFY(!project.isModified());
        QVERIFY(!QFile::exists(autosave.recoveryFile()));
    }

    void intervalWritesWhileModified()
    {
        Project project;
        project.addTake(syntheticTake(500, {100}));
        AutosaveManager autosave(&project);
        autosave.setQuietPeriod(100000);
        autosave.setInterval(60);
        QSignalSpy spy(&autosave, &AutosaveManager::saved);
        QVERIFY(project.take(0)->insertCut(200).ok());
        QVERIFY(spy.wait(2000));
        QVERIFY(QFile::exists(autosave.recoveryFile()));
        // nothing new: the interval does not rewrite
        QTest::qWait(200);
        QCOMPARE(spy.count(), 1);
        autosave.discard();
        QVERIFY(!QFile::exists(autosave.recoveryFile()));
    }

    void recoveryAfterCrashIsOfferedAndRestores()
    {
        const QString projectPath = mWork.filePath(QStringLiteral("crash.mocapcut"));
        CutList expected;
        QString recoveryFile;
        {
            Project *project = nullptr;
            AutosaveManager *autosave = nullptr;
            QVERIFY(startSavedProject(mTake, projectPath, project, autosave));
            MotionDocument *doc = project->take(0);
            QVERIFY(doc->insertCut(1234).ok());
            QVERIFY(doc->setClipLabel(doc->clipAt(1234), QStringLiteral("recovered label")).ok());
            QVERIFY(doc->setClipExcluded(0, true).ok());
            QVERIFY(autosave->saveNow());
            expected = doc->cutList();
            recoveryFile = autosave->recoveryFile();
            // The recovery must not be written by this process id (its own is never offered).
            QVERIFY(setWriterPid(recoveryFile, 999999));
            abandonAutosave(project, autosave);
            delete project;
        }
        QVERIFY(QFile::exists(recoveryFile));
        const QList<RecoveryInfo> found = AutosaveManager::findRecoveries();
        QCOMPARE(found.size(), 1);
        QCOMPARE(found[0].projectPath, projectPath);
        QCOMPARE(found[0].takeCount, 1);
        QCOMPARE(found[0].pid, qint64(999999));
        QVERIFY(found[0].savedAt.isValid());
        QVERIFY(found[0].savedAt.secsTo(QDateTime::currentDateTimeUtc()) < 60);

        Project restored;
        LoadError error;
        QVERIFY2(AutosaveManager::restore(found[0], restored, error), qPrintable(error.toString()));
        QCOMPARE(restored.path(), projectPath);
        QVERIFY(restored.isModified());
        QCOMPARE(restored.take(0)->cutList(), expected);
        QCOMPARE(restored.take(0)->sourceState(), SourceState::Ok);
        // the user's file still has the state of the last real save
        LoadedProject onDisk;
        QVERIFY(loadProject(projectPath, onDisk, error));
        QVERIFY(onDisk.data.takes[0].cuts != expected);

        // saving the restored project removes the recovery
        AutosaveManager autosave(&restored);
        QString why;
        QVERIFY(saveProject(restored, projectPath, &why));
        QVERIFY(AutosaveManager::findRecoveries().isEmpty());
        QVERIFY(!QFile::exists(recoveryFile));
    }

    /**
     * The project file changed after the crashed session last saw it (the command-line tool
     * added a take): saving the recovered work over it is refused, as it would have been in
     * that session; Save As (overwriteChanged) still writes.
     */
    void aRecoveryNeverOverwritesAFileChangedSince()
    {
        const QString projectPath = mWork.filePath(QStringLiteral("changed.mocapcut"));
        QString recoveryFile;
        {
            Project *project = nullptr;
            AutosaveManager *autosave = nullptr;
            QVERIFY(startSavedProject(mTake, projectPath, project, autosave));
            QVERIFY(project->take(0)->insertCut(1234).ok());
            QVERIFY(autosave->saveNow());
            recoveryFile = autosave->recoveryFile();
            QVERIFY(setWriterPid(recoveryFile, 999998));
            abandonAutosave(project, autosave);
            // Another program rewrites the project file meanwhile (a second take).
            TakeData more;
            LoadError error;
            QString why;
            QVERIFY(loadNewTake(mTake, more, error));
            project->addTake(std::move(more));
            QVERIFY(saveProject(*project, projectPath, &why, true));
            delete project;
        }
        const QList<RecoveryInfo> found = AutosaveManager::findRecoveries();
        QCOMPARE(found.size(), 1);
        QVERIFY(found[0].projectStamp.size > 0);
        Project restored;
        LoadError error;
        QVERIFY2(AutosaveManager::restore(found[0], restored, error), qPrintable(error.toString()));
        AutosaveManager autosave(&restored);
        QString why;
        QVERIFY(!saveProject(restored, projectPath, &why));
        QVERIFY2(why.contains(QStringLiteral("another program changed the file")), qPrintable(why));
        LoadedProject onDisk;
        QVERIFY(loadProject(projectPath, onDisk, error));
        QCOMPARE(onDisk.data.takes.size(), size_t(2)); // the other program's take is still there
        QVERIFY(saveProject(restored, projectPath, &why, true));
        QVERIFY(!QFile::exists(recoveryFile));
    }

    /** Two processes on one project (read-only, Open Anyway) write two recovery files. */
    void eachProcessHasItsOwnRecoveryFile()
    {
        const QString project = mWork.filePath(QStringLiteral("shared.mocapcut"));
        QVERIFY(AutosaveManager::recoveryFileFor(project, 100) != AutosaveManager::recoveryFileFor(project, 101));
        QVERIFY(AutosaveManager::recoveryFileFor(QString(), 100) != AutosaveManager::recoveryFileFor(QString(), 101));
    }

    /**
     * A recovery file whose writer still runs is neither offered nor deleted by another process;
     * once the writer is gone (its session lock stale), it is offered.
     */
    void aRunningWritersRecoveryIsNotOffered()
    {
        QProcess writer; // stands in for another MocapCut: a process that is alive
        writer.start(QStringLiteral("sleep"), {QStringLiteral("60")});
        QVERIFY(writer.waitForStarted());
        const qint64 pid = writer.processId();
        QString file;
        {
            Project project;
            project.addTake(syntheticTake(300, {100}));
            AutosaveManager autosave(&project);
            autosave.setEnabled(false);
            QVERIFY(autosave.saveNow());
            file = AutosaveManager::recoveryFileFor(QString(), pid);
            QVERIFY(QFile::rename(autosave.recoveryFile(), file));
        }
        QVERIFY(setWriterPid(file, pid));
        QVERIFY(writeSessionLockOf(mRecovery.path(), pid, "sleep"));
        QVERIFY(AutosaveSession::isWriterRunning(mRecovery.path(), pid));
        QVERIFY(AutosaveManager::findRecoveries().isEmpty());
        QVERIFY(QFile::exists(file));

        writer.kill(); // the writer crashes: its lock is stale, its work is offered
        QVERIFY(writer.waitForFinished());
        QVERIFY(!AutosaveSession::isWriterRunning(mRecovery.path(), pid));
        const QList<RecoveryInfo> found = AutosaveManager::findRecoveries();
        QCOMPARE(found.size(), 1);
        QCOMPARE(found[0].recoveryFile, file);
        QVERIFY(!QFile::exists(AutosaveSession::lockPathFor(mRecovery.path(), pid)));
    }

    /** While this process has written a recovery, its session lock says so to every other process. */
    void writingHoldsTheSessionLock()
    {
        Project project;
        project.addTake(syntheticTake(300, {100}));
        AutosaveManager autosave(&project);
        autosave.setEnabled(false);
        QVERIFY(autosave.saveNow());
        QLockFile other(AutosaveSession::lockPathFor(mRecovery.path(), QCoreApplication::applicationPid()));
        other.setStaleLockTime(0);
        QVERIFY(!other.tryLock(0));
        QCOMPARE(other.error(), QLockFile::LockFailedError);
        autosave.discard();
    }

    void untitledRecoveryIsHandedOver()
    {
        RecoveryInfo info;
        {
            Project project;
            project.addTake(syntheticTake(300, {100}));
            AutosaveManager autosave(&project);
            QVERIFY(autosave.saveNow());
            info.recoveryFile = autosave.recoveryFile();
            info.pid = 4242;
            QVERIFY(QFile::exists(info.recoveryFile));
            // pretend another process wrote it
            const QString other = AutosaveManager::recoveryFileFor(QString(), 4242);
            QVERIFY(QFile::rename(info.recoveryFile, other));
            info.recoveryFile = other;
            autosave.setEnabled(false);
        }
        // the synthetic take has no source file: it restores as missing, cuts kept
        Project restored;
        LoadError error;
        QVERIFY(AutosaveManager::restore(info, restored, error));
        QVERIFY(restored.path().isEmpty());
        QCOMPARE(restored.take(0)->cutList().cutFrames(), std::vector<int>{100});
        QCOMPARE(restored.take(0)->sourceState(), SourceState::Missing);
        AutosaveManager autosave(&restored);
        QVERIFY(QFile::exists(autosave.recoveryFile()));  // now this process's file
        QVERIFY(!QFile::exists(info.recoveryFile));
        autosave.discard();
        QVERIFY(!QFile::exists(autosave.recoveryFile()));
    }
};

QTEST_GUILESS_MAIN(TestAutosave)
#include "tst_autosave.moc"
