// SPDX-License-Identifier: GPL-3.0-or-later
// Edit ▸ Find Clips by Label on three CMU takes curated from their ground truth: the dialog
// starts with the label of the clip under the playhead, lists every clip with it across the
// takes, ignores case, follows an edit made while it is open, and a row shows its clip in its
// take (the take becomes current, the clip selected), Play plays it, and Export Selected
// writes just the selected clips through the window's export.
#include "analysis/evaluation.h"
#include "chart/signalchart.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "i18n/translationmanager.h"
#include "io/clipexporter.h"
#include "library/libraryclipsdialog.h"
#include "library/libraryclipsmodel.h"
#include "playback/playbackcontroller.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

#include <QAction>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;

namespace {

QString dataFile(const QString &relative) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relative; }

void addCurated(Project &project, const QString &name)
{
    TakeData data;
    LoadError error;
    if (!loadNewTake(dataFile(QStringLiteral("cmu/bvh/%1.bvh").arg(name)), data, error, false))
        qFatal("cannot load %s: %s", qPrintable(name), qPrintable(error.toString()));
    MotionDocument *doc = project.take(project.addTake(std::move(data)));
    QString why;
    const std::optional<GroundTruth> gt = GroundTruth::readFile(dataFile(QStringLiteral("groundtruth/%1.json").arg(name)), &why);
    CutList cuts;
    if (!gt || !curatedCutsFromTruth(*gt, doc->frameCount(), cuts).isEmpty() || !applyCuratedCuts(*doc, cuts).isEmpty())
        qFatal("cannot curate %s", qPrintable(name));
}

} // namespace

class TestLibraryClipsDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_libraryclipsdialog"));
        QSettings().clear();
    }

    void findShowPlayAndExport()
    {
        TranslationManager tm; // the English plurals ("3 clips")
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        MainWindow w;
        w.documents()->setInteractive(false);
        w.show();
        Project &project = *w.documents()->project();
        for (const char *t : {"13_29", "13_30", "14_14"})
            addCurated(project, QLatin1String(t));
        w.documents()->setCurrentDocument(project.take(0));
        w.playback()->setFrame(100); // in 13_29's JumpJack

        QVERIFY(w.findClipsAction()->isEnabled());
        QCOMPARE(w.findClipsAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
        w.findClipsAction()->trigger();
        LibraryClipsDialog *dialog = w.libraryClipsDialog();
        QVERIFY(dialog && dialog->isVisible());
        QCOMPARE(dialog->label(), QStringLiteral("JumpJack"));
        const LibraryClipsModel &model = *dialog->model();
        QCOMPARE(model.rowCount(), 3); // one per take
        for (int r = 0; r < 3; ++r) {
            QCOMPARE(model.clipAt(r).take, r);
            QCOMPARE(model.clipAt(r).label, QStringLiteral("JumpJack"));
            QCOMPARE(model.data(model.index(r, LibraryClipsModel::TakeColumn)).toString(), project.take(r)->name());
        }
        QCOMPARE(dialog->summaryText(), QStringLiteral("3 clips labelled \u201cJumpJack\u201d in 3 takes"));
        dialog->setLabel(QStringLiteral("jumpjack"));
        QCOMPARE(model.rowCount(), 3);

        // An edit while it is open: 14_14's JumpJack renamed, the list follows.
        MotionDocument *t1414 = project.take(2);
        QVERIFY(t1414->setClipLabel(model.clipAt(2).clip, QStringLiteral("StarJump")).ok());
        QTRY_COMPARE(model.rowCount(), 2);
        t1414->undoStack()->undo();
        QTRY_COMPARE(model.rowCount(), 3);

        // A row shows its clip: 13_30 becomes current with that clip selected.
        dialog->selectRow(1);
        const LibraryClip c = model.clipAt(1);
        QCOMPARE(w.documents()->currentDocument(), project.take(1));
        QCOMPARE(w.chart()->selectedClip(), c.clip);
        QCOMPARE(w.playback()->currentFrame(), c.first);
        auto *play = dialog->findChild<QPushButton *>(QStringLiteral("libraryClipsPlay"));
        QVERIFY(play->isEnabled());
        play->click();
        QVERIFY(w.playback()->isPlaying());
        QCOMPARE(w.playback()->rangeFirst(), c.first);
        QCOMPARE(w.playback()->rangeLast(), c.last);
        w.playback()->pause();

        // Export Selected: two rows, through the window's export (one manifest, the takes' numbering).
        dialog->view()->selectAll();
        dialog->view()->selectionModel()->select(dialog->view()->model()->index(0, 0),
                                                 QItemSelectionModel::Deselect | QItemSelectionModel::Rows);
        const std::vector<LibraryClip> selected = dialog->selectedClips();
        QCOMPARE(int(selected.size()), 2);
        auto *exportButton = dialog->findChild<QPushButton *>(QStringLiteral("libraryClipsExport"));
        QVERIFY(exportButton->isEnabled());
        QCOMPARE(exportButton->text(), QStringLiteral("&Export 2 Selected\u2026"));
        // The window's handler asks for a format and a folder; here the request is checked and
        // the export it leads to is run with a folder.
        disconnect(dialog, &LibraryClipsDialog::exportRequested, nullptr, nullptr);
        QSignalSpy requested(dialog, &LibraryClipsDialog::exportRequested);
        exportButton->click();
        QCOMPARE(requested.count(), 1);
        QTemporaryDir out;
        QVERIFY(w.documents()->exportLibraryClips(requested.first().first().value<std::vector<LibraryClip>>(), out.path()));
        QList<ExportedClip> written;
        QVERIFY(ClipExporter::readManifest(out.path(), written));
        QCOMPARE(written.size(), 2);
        QCOMPARE(written[0].take, QStringLiteral("13_30"));
        QCOMPARE(written[1].take, QStringLiteral("14_14"));
        for (const ExportedClip &e : std::as_const(written))
            QCOMPARE(e.label, QStringLiteral("JumpJack"));
    }
};

QTEST_MAIN(TestLibraryClipsDialog)
#include "tst_libraryclipsdialog.moc"
