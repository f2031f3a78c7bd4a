// SPDX-License-Identifier: GPL-3.0-or-later
// "One project, one writer" in the editor's file operations: the lock is taken only once a
// project has opened (a file that fails to open leaves the open project locked and holds no
// lock), a recovered project is locked at once, and given up only when the project is
// closed. Another process is simulated by a second ProjectLock of this process (QLockFile
// treats it as held by someone else).
#include "project/autosavemanager.h"
#include "document/project.h"
#include "project/projectio.h"
#include "project/projectlock.h"
#include "documenttesthelpers.h"
#include "window/documentcontroller.h"

#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** Whether some process (this one included) holds path's project lock. */
bool isLockedByAnyone(const QString &path)
{
    ProjectLock probe(path);
    return probe.tryLock() == ProjectLock::Result::HeldByOther;
}

bool saveSmallProject(const QString &path)
{
    Project p;
    TakeData data;
    LoadError error;
    if (!loadNewTake(dataPath(QStringLiteral("cmu/asf_amc/02_01.amc")), data, error, true))
        return false;
    p.addTake(std::move(data));
    QString why;
    return saveProject(p, path, &why);
}

} // namespace

class TestProjectLocking : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mRecovery;
    QTemporaryDir mWork;

    /** A recovery of project path left by a process (pid 999999) that crashed after an edit. */
    RecoveryInfo crashedSessionsRecovery(const QString &path)
    {
        LoadedProject loaded;
        LoadError error;
        if (!loadProject(path, loaded, error))
            return {};
        Project project;
        applyLoadedProject(project, std::move(loaded));
        AutosaveManager autosave(&project);
        autosave.setEnabled(false);
        if (!project.take(0)->insertCut(77).ok() || !autosave.saveNow())
            return {};
        const QString crashed = AutosaveManager::recoveryFileFor(path, 999999);
        QFile::remove(crashed);
        QJsonObject root = QJsonDocument::fromJson(testing::fileBytes(autosave.recoveryFile())).object();
        QJsonObject rec = root.value(QStringLiteral("recovery")).toObject();
        rec.insert(QStringLiteral("pid"), 999999);
        root.insert(QStringLiteral("recovery"), rec);
        QFile out(crashed);
        if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(root).toJson()) <= 0)
            return {};
        out.close();
        autosave.discard();
        const QList<RecoveryInfo> found = AutosaveManager::findRecoveries();
        return found.size() == 1 ? found.first() : RecoveryInfo();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(mRecovery.isValid() && mWork.isValid());
        AutosaveManager::setRecoveryDirectory(mRecovery.path());
    }

    void aFailedOpenKeepsTheOpenProjectLocked()
    {
        const QString path = mWork.filePath(QStringLiteral("open.mocapcut"));
        QVERIFY(saveSmallProject(path));
        const QByteArray bytes = testing::fileBytes(path);
        const QString broken = mWork.filePath(QStringLiteral("truncated.mocapcut"));
        QFile out(broken);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes.left(bytes.size() / 2));
        out.close();

        DocumentController editor(nullptr);
        editor.setInteractive(false);
        QVERIFY(editor.openProject(path));
        QVERIFY(isLockedByAnyone(path));
        bool brokenLockedDuringTheMessage = true;
        connect(&editor, &DocumentController::errorOccurred, this, [&] { brokenLockedDuringTheMessage = isLockedByAnyone(broken); });
        QVERIFY(!editor.openProject(broken)); // "Cannot Open Project", OK
        QVERIFY(!brokenLockedDuringTheMessage);
        QCOMPARE(editor.project()->path(), path);
        QVERIFY2(isLockedByAnyone(path), "the open project's lock was given up");
        QVERIFY2(!isLockedByAnyone(broken), "the file that did not open is locked");
        QVERIFY(!QFile::exists(ProjectLock::lockPathFor(broken)));

        // A second window on the open project is told so (and opens read-only by default).
        DocumentController second(nullptr);
        second.setInteractive(false);
        QVERIFY(second.openProject(path));
        QVERIFY(second.isReadOnly());

        // Closing the project gives its lock up.
        QVERIFY(editor.newProject());
        QVERIFY(!isLockedByAnyone(path));
    }

    /** File ▸ Close Project: asks before changes are lost, then gives the lock up and leaves no project. */
    void closeProjectReleasesTheLock()
    {
        const QString path = mWork.filePath(QStringLiteral("closed.mocapcut"));
        QVERIFY(saveSmallProject(path));
        DocumentController editor(nullptr);
        QVERIFY(editor.openProject(path));
        QVERIFY(isLockedByAnyone(path));
        QVERIFY(editor.project()->take(0)->insertCut(50).ok());
        QVERIFY(editor.project()->isModified());

        // Modified: the question quitting asks; Cancel keeps the project open and locked.
        QStringList asked;
        const auto answer = [&asked](QMessageBox::StandardButton button) {
            QTimer::singleShot(0, [&asked, button] {
                auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
                QVERIFY(box);
                asked << box->windowTitle();
                box->button(button)->click();
            });
        };
        answer(QMessageBox::Cancel);
        QVERIFY(!editor.closeProject());
        QCOMPARE(asked, QStringList{QStringLiteral("Unsaved Changes")});
        QCOMPARE(editor.project()->path(), path);
        QVERIFY(isLockedByAnyone(path));

        // Discard: closed, unlocked, nothing left of it; the file is as it was saved.
        const QByteArray saved = testing::fileBytes(path);
        QSignalSpy replaced(&editor, &DocumentController::projectReplaced);
        answer(QMessageBox::Discard);
        QVERIFY(editor.closeProject());
        QCOMPARE(asked.size(), 2);
        QCOMPARE(replaced.count(), 1);
        QCOMPARE(editor.project()->takeCount(), 0);
        QVERIFY(editor.project()->path().isEmpty());
        QVERIFY(!editor.project()->isModified());
        QVERIFY(!editor.currentDocument());
        QVERIFY2(!isLockedByAnyone(path), "Close Project kept the lock");
        QVERIFY(!QFile::exists(ProjectLock::lockPathFor(path)));
        QCOMPARE(testing::fileBytes(path), saved);

        // Another window can now have it as its own.
        DocumentController second(nullptr);
        second.setInteractive(false);
        QVERIFY(second.openProject(path));
        QVERIFY(!second.isReadOnly());
    }

    void aRecoveredProjectIsLockedAtOnce()
    {
        const QString path = mWork.filePath(QStringLiteral("recovered.mocapcut"));
        QVERIFY(saveSmallProject(path));
        const RecoveryInfo info = crashedSessionsRecovery(path);
        QCOMPARE(info.projectPath, path);

        DocumentController editor(nullptr);
        editor.setInteractive(false);
        QVERIFY(editor.recover(info));
        QCOMPARE(editor.project()->path(), path);
        QVERIFY(!editor.isReadOnly());
        QVERIFY2(isLockedByAnyone(path), "no lock after Recover");
        // This process is the recovery's writer now: no other window offers it.
        const QString mine = AutosaveManager::recoveryFileFor(path, QCoreApplication::applicationPid());
        QVERIFY(QFile::exists(mine));
        QVERIFY(!QFile::exists(info.recoveryFile));
        const QJsonObject rec = QJsonDocument::fromJson(testing::fileBytes(mine)).object().value(QStringLiteral("recovery")).toObject();
        QCOMPARE(qint64(rec.value(QStringLiteral("pid")).toDouble()), QCoreApplication::applicationPid());
        QVERIFY(editor.newProject());
        QVERIFY(!isLockedByAnyone(path));
    }

    void recoveringAProjectOpenElsewhereOpensItReadOnly()
    {
        const QString path = mWork.filePath(QStringLiteral("elsewhere.mocapcut"));
        QVERIFY(saveSmallProject(path));
        const RecoveryInfo info = crashedSessionsRecovery(path);
        QCOMPARE(info.projectPath, path);
        ProjectLock otherWindow(path);
        QCOMPARE(otherWindow.tryLock(), ProjectLock::Result::Locked);

        DocumentController editor(nullptr);
        editor.setInteractive(false); // answers the lock question with read-only
        QVERIFY(editor.recover(info));
        QVERIFY(editor.isReadOnly());
        QVERIFY(otherWindow.isLocked());
        const QByteArray before = testing::fileBytes(path);
        QVERIFY(!editor.save()); // never over the other window's file
        QCOMPARE(testing::fileBytes(path), before);
        editor.project()->clear(); // nothing to save on the way out
    }
};

QTEST_MAIN(TestProjectLocking)
#include "tst_projectlocking.moc"
