// Exporting from the editor: all takes of a project, asking before replacing files, a new folder typed by name.
#include "document/project.h"
#include "io/clipexporter.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/exportfolderdialog.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"

#include <QDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestExportWorkflow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_exportworkflow"));
        QSettings().clear();
    }

    /** "Export All Takes…" is in the File menu and in the toolbar's export menu, enabled once a take is open. */
    void exportAllTakesIsOffered()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QAction *all = w.actions()->exportAllTakes;
        QVERIFY(all);
        QVERIFY(!all->isEnabled());
        auto *fileMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("fileMenu"));
        QVERIFY(fileMenu);
        QVERIFY(fileMenu->actions().contains(all));
        auto *button = w.findChild<QToolButton *>(QStringLiteral("exportToolButton"));
        QVERIFY(button);
        QCOMPARE(button->defaultAction(), w.actions()->exportClips);
        QVERIFY(button->menu());
        QVERIFY(button->menu()->actions().contains(all));
        QVERIFY(button->menu()->actions().contains(w.actions()->exportSelectedClip));
        QVERIFY(w.openPaths({sampleTakePath()}));
        QVERIFY(all->isEnabled());
    }

    /** Every take into one folder; a second export asks before replacing anything. */
    void exportAllAsksBeforeReplacing()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        Project *project = w.documents()->project();
        QCOMPARE(project->takeCount(), 2);
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("all"));
        QStringList asked;
        bool answer = false;
        w.documents()->setOverwriteQuestion([&](const QString &, const QStringList &files) {
            asked = files;
            return answer;
        });
        QVERIFY(w.documents()->exportProject(out));
        QVERIFY(asked.isEmpty());
        int expected = 0;
        for (const MotionDocument *d : project->takes())
            expected += d->clipCount();
        const QStringList written = QDir(out).entryList({QStringLiteral("*.bvh")});
        QCOMPARE(written.size(), expected);
        QVERIFY(written.first().startsWith(QStringLiteral("13_29")));
        QVERIFY(written.last().startsWith(QStringLiteral("14_14")));

        const QString first = QDir(out).filePath(written.first());
        QFile::resize(first, 3);
        QVERIFY(!w.documents()->exportProject(out));  // the user says no
        QCOMPARE(asked.size(), expected);
        QCOMPARE(QFileInfo(first).size(), 3);
        answer = true;
        asked.clear();
        QVERIFY(w.documents()->exportProject(out));
        QCOMPARE(asked.size(), expected);
        QVERIFY(QFileInfo(first).size() > 3);
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(out, manifest));
        QCOMPARE(manifest.size(), expected);

        // Without a question to ask (no interaction), nothing is replaced.
        w.documents()->setOverwriteQuestion({});
        QFile::resize(first, 3);
        QVERIFY(!w.documents()->exportClips(out));
        QCOMPARE(QFileInfo(first).size(), 3);
    }

    /** The folder dialog takes the name of a folder that does not exist yet and creates it. */
    void folderDialogCreatesTypedFolder()
    {
        QTemporaryDir dir;
        ExportFolderDialog dialog(nullptr, QStringLiteral("Export"), dir.path());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *name = dialog.findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
        QVERIFY(name);
        QTest::keyClicks(name, QStringLiteral("fresh clips"));
        QPushButton *button = dialog.acceptButton();
        QVERIFY(button);
        QVERIFY2(button->isEnabled(), "a new folder's name must be accepted");
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        const QString expected = QDir(dir.path()).filePath(QStringLiteral("fresh clips"));
        QVERIFY(QFileInfo(expected).isDir());
        QCOMPARE(dialog.folder(), QDir::cleanPath(expected));
    }
};

QTEST_MAIN(TestExportWorkflow)
#include "tst_exportworkflow.moc"
