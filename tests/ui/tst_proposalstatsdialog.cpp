// SPDX-License-Identifier: GPL-3.0-or-later
// View ▸ How the Proposals Did: per take and pooled, the numbers of library/proposalstats on
// real takes (13_29 and 13_30 proposed by the change points, 13_29 curated from its ground
// truth), following edits live; the window's action opens it.
#include "analysis/evaluation.h"
#include "library/curatedlibrary.h"
#include "library/libraryproposer.h"
#include "retrieval/detectorchooser.h"
#include "document/project.h"
#include "project/projectio.h"
#include "library/proposalstats.h"
#include "proposals/proposalstatsdialog.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QStyledItemDelegate>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

using namespace mocapcut;

namespace {

MotionDocument *addTake(Project &project, const char *name)
{
    TakeData data;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh"), data, error,
                     true, {}, params))
        qFatal("cannot load %s: %s", name, qPrintable(error.toString()));
    return project.take(project.addTake(std::move(data)));
}

bool curate(MotionDocument *doc, const char *name)
{
    const std::optional<GroundTruth> gt =
        GroundTruth::readFile(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/groundtruth/") + QLatin1String(name) + QStringLiteral(".json"));
    CutList cuts;
    return gt && curatedCutsFromTruth(*gt, doc->frameCount(), cuts).isEmpty() && applyCuratedCuts(*doc, cuts).isEmpty();
}

QString cell(const QTableWidget *t, int row, int column) { return t->item(row, column) ? t->item(row, column)->text() : QString(); }

/** Counts how often the table measures a cell: what sizing its columns to their contents costs. */
class CountingDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        ++count;
        return QStyledItemDelegate::sizeHint(option, index);
    }
    mutable qint64 count = 0;
};

} // namespace

class TestProposalStatsDialog : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { qRegisterMetaType<MotionDocument *>(); }

    /**
     * The view says which detector Automatic picks for added takes and why, made for the curated
     * takes as they are: on opening (no take added yet), and again after another take is curated.
     */
    void saysWhyAutomaticChose()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        QVERIFY(curate(addTake(project, "13_29"), "13_29"));
        QVERIFY(curate(addTake(project, "14_14"), "14_14"));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), 120000);
        QVERIFY(!proposer.choice()); // nothing added since the takes were curated: no decision yet
        ProposalStatsDialog dialog(&project);
        dialog.setProposer(&proposer);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *choice = dialog.findChild<QLabel *>(QStringLiteral("proposalStatsChoice"));
        QVERIFY(choice);
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && proposer.isChoiceCurrent(), 120000);
        QCOMPARE(proposer.choice()->heldOutTakes, 2);
        QTRY_COMPARE(choice->text(), QStringLiteral("Automatic detector for added takes: ") + proposer.choice()->explanation());
        QVERIFY(choice->isVisible());
        QVERIFY(choice->text().contains(QStringLiteral("edits per take")));

        // Added and curated: the decision shown is made again on the three curated takes.
        MotionDocument *third = addTake(project, "13_30");
        proposer.takeOpened(third);
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), 120000);
        QVERIFY(curate(third, "13_30"));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && proposer.isChoiceCurrent() && proposer.choice()->heldOutTakes == 3, 120000);
        QTRY_COMPARE(choice->text(), QStringLiteral("Automatic detector for added takes: ") + proposer.choice()->explanation());
        QVERIFY2(choice->text().contains(QStringLiteral("on 3 curated take")), qPrintable(choice->text()));
    }

    /** The comparison the view starts, cancelled by the user, is not started again by the view's own refresh. */
    void aCancelledComparisonStaysCancelled()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        QVERIFY(curate(addTake(project, "13_29"), "13_29"));
        QVERIFY(curate(addTake(project, "14_14"), "14_14"));
        QVERIFY(curate(addTake(project, "13_30"), "13_30"));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), 120000);
        ProposalStatsDialog dialog(&project);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.setProposer(&proposer); // starts the comparison
        if (!proposer.isBusy())
            QSKIP("the comparison finished before it could be cancelled");
        QSignalSpy busy(&proposer, &LibraryProposer::busyChanged);
        proposer.cancel();
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), 120000);
        if (proposer.isChoiceCurrent())
            QSKIP("the comparison finished before it could be cancelled");
        QTest::qWait(600); // several of the view's refreshes
        QVERIFY(proposer.isIdle());
        QVERIFY(!proposer.isChoiceCurrent());
        QCOMPARE(busy.count(), 1); // off once, never on again
        auto *choice = dialog.findChild<QLabel *>(QStringLiteral("proposalStatsChoice"));
        QVERIFY2(choice->text().contains(QStringLiteral("not compared yet")), qPrintable(choice->text()));
    }

    void showsTheProjectsNumbers()
    {
        Project project;
        MotionDocument *a = addTake(project, "13_29");
        addTake(project, "13_30");
        QVERIFY(curate(a, "13_29"));
        ProposalStatsDialog dialog(&project);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *table = dialog.findChild<QTableWidget *>(QStringLiteral("proposalStatsTable"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 3); // 13_29, 13_30 (not curated), pooled
        const ProjectProposalStats stats = proposalStatsOf(project);
        const ProposalEdits &e = stats.takes[0].edits;
        QCOMPARE(cell(table, 0, 0), QStringLiteral("13_29"));
        QCOMPARE(cell(table, 0, 2), QString::number(e.proposedCuts));
        QCOMPARE(cell(table, 0, 4), QString::number(e.matched));
        QCOMPARE(cell(table, 0, 5), QString::number(e.moved));
        QCOMPARE(cell(table, 0, 8), QString::number(e.edits()));
        QCOMPARE(cell(table, 0, 9), QStringLiteral("5"));
        QCOMPARE(e.edits(), 6); // 13_29's change points: 1 delete, 1 insert, 4 drags (docs/EVALUATION.md)
        QCOMPARE(cell(table, 1, 0), QStringLiteral("13_30"));
        QCOMPARE(cell(table, 1, 3), QStringLiteral("not curated yet"));
        QCOMPARE(cell(table, 2, 8), QStringLiteral("6"));
        const QString summary = dialog.findChild<QLabel *>(QStringLiteral("proposalStatsSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("6 edits")), qPrintable(summary));
        // The change points proposed no label: said so, not "0 of 0 proposed labels were accepted".
        QVERIFY2(summary.endsWith(QStringLiteral("no label was proposed.")), qPrintable(summary));

        // Curating the second take and undoing it: the view follows.
        MotionDocument *b = project.take(1);
        QVERIFY(curate(b, "13_30"));
        QTRY_COMPARE(cell(table, 1, 8), QString::number(proposalStatsOf(project).takes[1].edits.edits()));
        QCOMPARE(cell(table, 2, 9), QStringLiteral("9"));
        b->undoStack()->undo();
        QTRY_COMPARE(cell(table, 1, 3), QStringLiteral("not curated yet"));
    }

    /**
     * A library of 300 takes: filling the table measures each column about once, not again after
     * every cell (which froze the window for seconds at every refresh, O(takes²)), and the
     * columns still fit their contents.
     */
    void fillsALibraryOfHundredsOfTakesWithoutRemeasuringEveryCell()
    {
        Project project;
        MotionDocument *first = addTake(project, "13_30");
        // Copies of a real take's proposal, without its motion: the view reads only the records.
        TakeData data = first->data();
        data.take = Take();
        data.features.reset();
        data.detection.reset();
        constexpr int kTakes = 300;
        for (int i = 1; i < kTakes; ++i) {
            TakeData copy = data;
            copy.name = QStringLiteral("take-%1").arg(i, 4, 10, QLatin1Char('0'));
            project.addTake(std::move(copy));
        }
        ProposalStatsDialog dialog(&project);
        auto *table = dialog.findChild<QTableWidget *>(QStringLiteral("proposalStatsTable"));
        QVERIFY(table);
        CountingDelegate delegate;
        table->setItemDelegate(&delegate);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QCoreApplication::processEvents();
        delegate.count = 0;
        dialog.refresh();
        QCoreApplication::processEvents(); // the header's one delayed measuring
        QCOMPARE(table->rowCount(), kTakes + 1);
        const qint64 cells = qint64(table->rowCount()) * table->columnCount();
        // One pass over the cells measures every column; re-measuring after each cell costs ~rows times that.
        QVERIFY2(delegate.count < 4 * cells, qPrintable(QStringLiteral("%1 measurements for %2 cells").arg(delegate.count).arg(cells)));
        // Sized to their contents all the same: "not curated yet" fits its column.
        const int curated = 3;
        QVERIFY(table->columnWidth(curated) >= table->fontMetrics().horizontalAdvance(QStringLiteral("not curated yet")));
        QCOMPARE(table->horizontalHeader()->sectionResizeMode(curated), QHeaderView::ResizeToContents);
        QCOMPARE(table->horizontalHeader()->sectionResizeMode(1), QHeaderView::Stretch);
    }

    void windowActionOpensIt()
    {
        MainWindow w;
        QAction *action = w.findChild<QAction *>(QStringLiteral("actionProposalStats"));
        QVERIFY(action);
        action->trigger();
        QTRY_VERIFY(w.findChild<ProposalStatsDialog *>() && w.findChild<ProposalStatsDialog *>()->isVisible());
    }
};

QTEST_MAIN(TestProposalStatsDialog)
#include "tst_proposalstatsdialog.moc"
