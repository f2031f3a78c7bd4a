// SPDX-License-Identifier: GPL-3.0-or-later
// CutColumns: the per-pixel-column batching of the chart's cut lines.
#include "chart/cutcolumns.h"
#include "model/cutlist.h"

#include <QTest>

using namespace mocapcut;

class TestSignalChartColumns : public QObject {
    Q_OBJECT
private:
    static Cut cut(int frame, CutState state)
    {
        Cut c;
        c.frame = frame;
        c.state = state;
        return c;
    }

private slots:
    void mergesCutsSharingAColumn_data()
    {
        QTest::addColumn<double>("pixelsPerFrame");
        QTest::addColumn<int>("candidateLines");
        QTest::addColumn<int>("confirmedLines");
        // Candidates at 100, 103, 106, 150; confirmed at 104, 200.
        QTest::newRow("zoomed in (1 px/frame)") << 1.0 << 4 << 2;
        QTest::newRow("10 frames/px") << 0.1 << 3 << 2;      // 100 and 103 share column 10
        QTest::newRow("1000 frames/px") << 0.001 << 1 << 1;  // everything in column 0
    }
    void mergesCutsSharingAColumn()
    {
        QFETCH(double, pixelsPerFrame);
        QFETCH(int, candidateLines);
        QFETCH(int, confirmedLines);
        CutList cuts(1000);
        for (int f : {100, 103, 106, 150})
            cuts.insert(cut(f, CutState::Candidate));
        for (int f : {104, 200})
            cuts.insert(cut(f, CutState::Confirmed));
        CutColumns columns;
        columns.build(cuts, 0, 999, {0.0, 0.0, pixelsPerFrame}, 10.0, 90.0);
        QCOMPARE(int(columns.candidates().size()), candidateLines);
        QCOMPARE(int(columns.confirmed().size()), confirmedLines);
        QCOMPARE(columns.visitedCuts(), 6);
        for (const auto *lines : {&columns.candidates(), &columns.confirmed()}) {
            double previous = -1;
            for (const QLineF &l : *lines) {
                QCOMPARE(l.x1(), l.x2());
                QCOMPARE(l.y1(), 10.0);
                QCOMPARE(l.y2(), 90.0);
                QCOMPARE(l.x1() - std::floor(l.x1()), 0.5); // centre of a pixel column
                QVERIFY(l.x1() > previous);                  // one line per column, left to right
                previous = l.x1();
            }
        }
    }

    void skipsHotCutsAndFramesOutsideTheRange()
    {
        CutList cuts(5000);
        for (int f = 100; f < 5000; f += 100)
            cuts.insert(cut(f, f % 200 == 0 ? CutState::Confirmed : CutState::Candidate));
        CutColumns columns;
        // 1 px/frame, offset: frame 1000 at x = 20.
        columns.build(cuts, 1000, 2000, {1000.0, 20.0, 1.0}, 0.0, 50.0, 1200, 1500);
        QCOMPARE(columns.visitedCuts(), 11);                     // 1000 ... 2000, not the whole list
        QCOMPARE(int(columns.confirmed().size()), 6 - 1);        // 1000..2000 step 200 without 1200
        QCOMPARE(int(columns.candidates().size()), 5 - 1);       // 1100..1900 step 200 without 1500
        QCOMPARE(columns.confirmed().front().x1(), 20.5);
        for (const QLineF &l : columns.candidates())
            QVERIFY(l.x1() != 520.5);
        // Reused buffers: a second build starts afresh.
        columns.build(cuts, 4950, 4999, {0.0, 0.0, 1.0}, 0.0, 50.0);
        QCOMPARE(columns.visitedCuts(), 0);
        QVERIFY(columns.candidates().empty() && columns.confirmed().empty());
    }
};

QTEST_GUILESS_MAIN(TestSignalChartColumns)
#include "tst_signalchartcolumns.moc"
