// SPDX-License-Identifier: GPL-3.0-or-later
// Files opened together (chosen at once, dropped, given on the command line) that cannot be
// read are reported in one message, after the readable ones have opened: never a dialog per
// file. The message names every file with the reader's line and what was expected.
#include "document/project.h"
#include "documenttesthelpers.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "project/autosavemanager.h"

#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QFile>
#include <QMessageBox>
#include <QMimeData>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** Every message box that comes up while it lives: its title and all of its text, then OK. */
class MessageBoxCatcher : public QObject {
public:
    struct Seen {
        QString title;
        QString text; ///< text, informative text and details
        int takesOpen = 0; ///< the project's takes when it came up
    };

    explicit MessageBoxCatcher(const Project *project) : mProject(project)
    {
        mPoll.setInterval(20);
        connect(&mPoll, &QTimer::timeout, this, [this] {
            QMessageBox *box = nullptr;
            for (QWidget *w : QApplication::topLevelWidgets())
                if (auto *b = qobject_cast<QMessageBox *>(w); b && b->isVisible())
                    box = b;
            if (!box)
                return;
            seen.append({box->windowTitle(), box->text() + QLatin1Char('\n') + box->informativeText() + QLatin1Char('\n') + box->detailedText(),
                         mProject->takeCount()});
            box->done(QMessageBox::Ok);
        });
        mPoll.start();
    }

    QList<Seen> seen;

private:
    const Project *mProject;
    QTimer mPoll;
};

QString broken(const char *name)
{
    return dataPath(QStringLiteral("broken/") + QLatin1String(name));
}

} // namespace

class TestOpenFailures : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mWork;
    QTemporaryDir mRecovery;

    /** One readable take and six files that are not (four broken BVH, a broken project, a text file). */
    QStringList mixedFiles() const
    {
        return {broken("too_few_values.bvh"),
                broken("missing_offset.bvh"),
                dataPath(QStringLiteral("cmu/asf_amc/02_01.amc")),
                broken("unknown_channel.bvh"),
                broken("frames_not_a_number.bvh"),
                dataPath(QStringLiteral("projects/broken_cut_not_integer.mocapcut")),
                mWork.filePath(QStringLiteral("notes.txt"))};
    }

    static void checkOneReportNamesEveryFile(const QList<MessageBoxCatcher::Seen> &seen, const QStringList &files)
    {
        QCOMPARE(seen.size(), 1);
        const MessageBoxCatcher::Seen &report = seen.first();
        QCOMPARE(report.title, QStringLiteral("Some Files Did Not Open"));
        // "6 files" with the English catalogue's plural, "6 file(s)" without it (the test loads none).
        QVERIFY2(report.text.startsWith(QStringLiteral("6 file")) && report.text.contains(QStringLiteral("could not be opened:")), qPrintable(report.text));
        QCOMPARE(report.takesOpen, 1); // the readable take was open before the report came up
        for (const QString &file : files) {
            if (file.endsWith(QLatin1String("02_01.amc"))) {
                QVERIFY2(!report.text.contains(QStringLiteral("02_01.amc")), qPrintable(report.text));
                continue;
            }
            QVERIFY2(report.text.contains(QFileInfo(file).fileName()), qPrintable(file + QStringLiteral(" not in:\n") + report.text));
        }
        // The readers' own messages: file, line (and column) and what was expected.
        for (const char *bvh : {"too_few_values.bvh", "missing_offset.bvh", "unknown_channel.bvh", "frames_not_a_number.bvh"}) {
            const QRegularExpression located(QRegularExpression::escape(QLatin1String(bvh)) + QStringLiteral(":\\d+(:\\d+)?: \\S"));
            QVERIFY2(located.match(report.text).hasMatch(), qPrintable(QLatin1String(bvh) + QStringLiteral(" without its line in:\n") + report.text));
        }
        QVERIFY(report.text.contains(QStringLiteral("unknown channel")));
        // Listed in the order given, although the project was opened before the takes.
        int previous = -1;
        for (const QString &file : files) {
            const int at = int(report.text.indexOf(QFileInfo(file).fileName()));
            if (at < 0)
                continue;
            QVERIFY2(at > previous, qPrintable(file));
            previous = at;
        }
        QVERIFY2(report.text.contains(QStringLiteral("cut 1 frame: expected a whole number, found 420.5")), qPrintable(report.text));
        QVERIFY(report.text.contains(QStringLiteral("notes.txt: not a take (")));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_openfailures"));
        QSettings().clear();
        QVERIFY(mWork.isValid() && mRecovery.isValid());
        AutosaveManager::setRecoveryDirectory(mRecovery.path());
        QFile notes(mWork.filePath(QStringLiteral("notes.txt")));
        QVERIFY(notes.open(QIODevice::WriteOnly));
        notes.write("not a take\n");
    }

    void openingSeveralBadFilesShowsOneReport()
    {
        DocumentController controller(nullptr);
        QVERIFY(controller.isInteractive());
        QSignalSpy errors(&controller, &DocumentController::errorOccurred);
        MessageBoxCatcher catcher(controller.project());
        QVERIFY(controller.openPaths(mixedFiles()));
        QCOMPARE(controller.project()->takeCount(), 1);
        QCOMPARE(errors.count(), 6); // each failure is still its own signal (status bar, tests)
        checkOneReportNamesEveryFile(catcher.seen, mixedFiles());
    }

    void droppingSeveralBadFilesShowsOneReport()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QMimeData mime;
        QList<QUrl> urls;
        for (const QString &f : mixedFiles())
            urls << QUrl::fromLocalFile(f);
        mime.setUrls(urls);
        MessageBoxCatcher catcher(window.documents()->project());
        // As a drag does: the window accepts the files entering it, then they are dropped (Qt
        // delivers a drop only to the widget that accepted the drag).
        QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &drop);
        QTRY_COMPARE_WITH_TIMEOUT(catcher.seen.size(), 1, 20000);
        QTest::qWait(200); // no second box comes up
        checkOneReportNamesEveryFile(catcher.seen, mixedFiles());
    }

    /**
     * A folder dropped on the window (or given on the command line) opens every take below it,
     * subfolders included; its unreadable files are reported in the one message, and a folder
     * without a take says so instead of "not a take or a MocapCut project".
     */
    void droppingAFolderOpensEveryTakeBelowIt()
    {
        QTemporaryDir library;
        QVERIFY(QDir().mkpath(library.filePath(QStringLiteral("subject13"))));
        QVERIFY(QDir().mkpath(library.filePath(QStringLiteral("subject02/incoming"))));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), library.filePath(QStringLiteral("subject13/13_30.bvh"))));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02.asf")), library.filePath(QStringLiteral("subject02/02.asf"))));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02_01.amc")), library.filePath(QStringLiteral("subject02/02_01.amc"))));
        QVERIFY(QFile::copy(broken("too_few_values.bvh"), library.filePath(QStringLiteral("subject02/incoming/too_few_values.bvh"))));
        QTemporaryDir empty;
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(library.path()), QUrl::fromLocalFile(empty.path())});
        MessageBoxCatcher catcher(window.documents()->project());
        QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &drop);
        QTRY_COMPARE_WITH_TIMEOUT(catcher.seen.size(), 1, 60000);
        const Project *project = window.documents()->project();
        QCOMPARE(project->takeCount(), 2);
        QCOMPARE(project->take(0)->name(), QStringLiteral("02_01")); // in path order: subject02 before subject13
        QCOMPARE(project->take(1)->name(), QStringLiteral("13_30"));
        const QString text = catcher.seen.first().text;
        QVERIFY2(text.contains(QStringLiteral("too_few_values.bvh:")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("no take in this folder or below it")) && !text.contains(QStringLiteral("not a take")),
                 qPrintable(text));
    }

    /** One file that fails keeps its own message and title. */
    void oneBadFileKeepsItsOwnMessage()
    {
        DocumentController controller(nullptr);
        MessageBoxCatcher catcher(controller.project());
        QVERIFY(!controller.openPaths({broken("too_few_values.bvh")}));
        QCOMPARE(catcher.seen.size(), 1);
        QCOMPARE(catcher.seen.first().title, QStringLiteral("Cannot Open Take"));
        QVERIFY2(catcher.seen.first().text.startsWith(broken("too_few_values.bvh") + QLatin1Char(':')), qPrintable(catcher.seen.first().text));
    }

    /** A long list shows its first files and says how many more; the details have them all. */
    void aLongListIsCut()
    {
        OpenFailureReport report;
        for (int i = 0; i < 20; ++i)
            report.add({QStringLiteral("/takes/t%1.bvh").arg(i), QStringLiteral("Cannot Open Take"), QStringLiteral("/takes/t%1.bvh:3: expected ROOT").arg(i)});
        std::unique_ptr<QMessageBox> box(report.createMessageBox(nullptr));
        QVERIFY(box->informativeText().contains(QStringLiteral("t0.bvh:3: expected ROOT")));
        QVERIFY(!box->informativeText().contains(QStringLiteral("/takes/")));
        QVERIFY(!box->informativeText().contains(QStringLiteral("t19.bvh")));
        QVERIFY2(box->informativeText().contains(QStringLiteral("and 8 more")), qPrintable(box->informativeText()));
        QVERIFY(box->detailedText().contains(QStringLiteral("/takes/t19.bvh:3: expected ROOT")));
    }
};

QTEST_MAIN(TestOpenFailures)
#include "tst_openfailures.moc"
