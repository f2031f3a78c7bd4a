#include "document/autosavemanager.h"
#include "document/project.h"
#include "documenttesthelpers.h"
#include "io/projectwriter.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {
QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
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
            auto *project = new Project;
            TakeData d;
            LoadError error;
            QVERIFY(loadNewTake(mTake, d, error));
            project->addTake(std::move(d));
            QString why;
            QVERIFY(saveProject(*project, projectPath, &why));
            auto *autosave = new AutosaveManager(project);
            MotionDocument *doc = project->take(0);
            QVERIFY(doc->insertCut(1234).ok());
            QVERIFY(doc->setClipLabel(doc->clipAt(1234), QStringLiteral("recovered label")).ok());
            QVERIFY(doc->setClipExcluded(0, true).ok());
            QVERIFY(autosave->saveNow());
            expected = doc->cutList();
            recoveryFile = autosave->recoveryFile();
            // "crash": nothing is closed cleanly; the objects are leaked on purpose, but the
            // recovery must not be written by this process id, so rewrite its pid.
            QFile f(recoveryFile);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
            f.close();
            QJsonObject rec = root.value(QStringLiteral("recovery")).toObject();
            rec.insert(QStringLiteral("pid"), 999999);
            root.insert(QStringLiteral("recovery"), rec);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(QJsonDocument(root).toJson());
            f.close();
            autosave->setEnabled(false);
            autosave->disconnect();
            project->disconnect(autosave);
            delete autosave;  // without discard(): the file stays as after a crash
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
