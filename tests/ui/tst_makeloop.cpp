// SPDX-License-Identifier: GPL-3.0-or-later
// "Make Loop…" in the editor: the dialog proposes the loop of a clip of jumping jacks on
// the real take (and refuses a clip of two actions), previews it on the chart and as a loop
// in the player, and accepting it is one undoable edit; the action is in the Clip menu.
#include "chart/signalchart.h"
#include "clips/cliplistview.h"
#include "clips/makeloopdialog.h"
#include "document/project.h"
#include "playback/playbackcontroller.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

/** The take's cuts replaced by confirmed cuts at frames (so the clips are known). */
void cutAt(MotionDocument &doc, const QList<int> &frames)
{
    doc.removeCutsInRange(1, doc.frameCount() - 1);
    for (int f : frames)
        QVERIFY(doc.insertCut(f).ok());
}

} // namespace

class TestMakeLoop : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_makeloop"));
        QSettings().clear();
    }

    void dialogProposesAndRefuses()
    {
        auto doc = loadDocument();
        cutAt(*doc, {469, 2310, 3252});  // clip 1: jumping jacks 0-468; clip 3: toe touches + knee raises
        MakeLoopDialog dialog(*doc, 0);
        QSignalSpy preview(&dialog, &MakeLoopDialog::previewChanged);
        dialog.show();
        QCOMPARE(preview.count(), 1);
        const LoopRange range = dialog.range();
        QVERIFY(range.isSet());
        QVERIFY(range.first >= 1 && range.last <= 468);
        QCOMPARE(preview.at(0).at(0).toInt(), range.first);
        QCOMPARE(preview.at(0).at(1).toInt(), range.last);
        auto *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
        QVERIFY(ok->isEnabled());
        QVERIFY(dialog.findChild<QLabel *>(QStringLiteral("loopSummary"))->text().contains(QStringLiteral("Loop: frames")));
        // Three cycles: a new proposal, previewed again.
        dialog.findChild<QSpinBox *>(QStringLiteral("loopCycles"))->setValue(3);
        QCOMPARE(preview.count(), 2);
        QCOMPARE(dialog.proposal().cycles, 3);
        const double period = dialog.proposal().periodFrames;
        QVERIFY(std::abs(dialog.range().frameCount() - 3 * period) <= period / 3.0 + 1);
        QVERIFY(dialog.range().frameCount() > range.frameCount());
        // The table of cycle counts: one row per count tried, the proposal's selected; choosing
        // a row chooses its count.
        auto *table = dialog.findChild<QTableWidget *>(QStringLiteral("loopCandidates"));
        QVERIFY(table && table->isVisible());
        QVERIFY(table->rowCount() >= 3);
        auto selectedCycles = [&] {
            const QList<QTableWidgetItem *> items = table->selectedItems();
            return items.isEmpty() ? -1 : items.front()->data(Qt::UserRole).toInt();
        };
        QCOMPARE(selectedCycles(), 3);
        int oneCycleRow = -1;
        for (int row = 0; row < table->rowCount(); ++row) {
            QVERIFY(table->item(row, 2)->text().toDouble() > 0.0); // seam in median steps
            if (table->item(row, 0)->text() == QLatin1String("1"))
                oneCycleRow = row;
        }
        QVERIFY(oneCycleRow >= 0);
        table->selectRow(oneCycleRow);
        QCOMPARE(dialog.findChild<QSpinBox *>(QStringLiteral("loopCycles"))->value(), 1);
        QCOMPARE(dialog.proposal().cycles, 1);
        QCOMPARE(preview.count(), 3);
        QCOMPARE(selectedCycles(), 1);

        MakeLoopDialog mixed(*doc, 2);
        QSignalSpy mixedPreview(&mixed, &MakeLoopDialog::previewChanged);
        mixed.show();
        QVERIFY(!mixed.range().isSet());
        QCOMPARE(mixedPreview.at(0).at(0).toInt(), -1);
        QVERIFY(!mixed.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->isEnabled());
        QVERIFY(mixed.findChild<QLabel *>(QStringLiteral("loopSummary"))->text().contains(QStringLiteral("No repeating cycle found")));
        QVERIFY(!mixed.findChild<QTableWidget *>(QStringLiteral("loopCandidates"))->isVisible());
    }

    void clipMenuMakesTheLoop()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        cutAt(*doc, {469});
        auto *clipMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("clipMenu"));
        QVERIFY(clipMenu);
        QAction *makeLoop = nullptr;
        for (QAction *a : clipMenu->actions())
            if (a->objectName() == QLatin1String("actionMakeLoop"))
                makeLoop = a;
        QVERIFY(makeLoop);
        w.clipList()->setCurrentClip(0);
        QVERIFY(makeLoop->isEnabled());
        const int entries = doc->undoStack()->count();
        // While the dialog is open the player loops the proposal and the chart shows it.
        bool previewed = false;
        QTimer::singleShot(300, this, [&] {
            auto *dialog = qobject_cast<MakeLoopDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            const auto [first, last] = w.chart()->selectedRange();
            previewed = first == dialog->range().first && last == dialog->range().last;
            dialog->accept();
        });
        makeLoop->trigger();
        QVERIFY(previewed);
        QCOMPARE(doc->undoStack()->count(), entries + 1);
        const Clip clip = doc->clip(0);
        QVERIFY(clip.hasLoop());
        QVERIFY(!w.chart()->hasSelectedRange());  // the preview is gone
        doc->undoStack()->undo();
        QVERIFY(!doc->clip(0).loop.isSet());
    }
};

QTEST_MAIN(TestMakeLoop)
#include "tst_makeloop.moc"
