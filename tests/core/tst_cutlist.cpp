// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/cutlist.h"

#include <QRandomGenerator>
#include <QTest>
#include <set>

using namespace mocapcut;

namespace {
Cut confirmed(int frame)
{
    Cut c;
    c.frame = frame;
    c.state = CutState::Confirmed;
    return c;
}
Cut candidate(int frame)
{
    Cut c;
    c.frame = frame;
    c.state = CutState::Candidate;
    c.evidence.frame = frame;
    c.evidence.detector = QStringLiteral("swing");
    return c;
}
}

class TestCutList : public QObject {
    Q_OBJECT
private slots:
    void emptyTakeHasOneClip()
    {
        CutList l(100);
        QCOMPARE(l.clipCount(), 1);
        QCOMPARE(l.clipFirst(0), 0);
        QCOMPARE(l.clipLast(0), 99);
        QCOMPARE(l.clipAt(0), 0);
        QCOMPARE(l.clipAt(99), 0);
        QCOMPARE(l.clipAt(100), -1);
        QCOMPARE(l.clipAt(-1), -1);
        QVERIFY(l.isValid());
        QCOMPARE(CutList(0).clipCount(), 0);
    }

    void clipRangesFollowCuts()
    {
        CutList l(100);
        l.insert(confirmed(60));
        l.insert(confirmed(20));
        QCOMPARE(l.cutFrames(), (std::vector<int>{20, 60}));
        QCOMPARE(l.clipCount(), 3);
        QCOMPARE(l.clip(0).first, 0);
        QCOMPARE(l.clip(0).last, 19);
        QCOMPARE(l.clip(1).first, 20);
        QCOMPARE(l.clip(1).last, 59);
        QCOMPARE(l.clip(2).first, 60);
        QCOMPARE(l.clip(2).last, 99);
        QCOMPARE(l.clipAt(19), 0);
        QCOMPARE(l.clipAt(20), 1);
        QCOMPARE(l.clipAt(59), 1);
        QCOMPARE(l.clipAt(60), 2);
        QCOMPARE(l.indexOf(60), 1);
        QCOMPARE(l.indexOf(61), -1);
        QCOMPARE(l.lowerBound(30), 1);
    }

    void validation_data()
    {
        QTest::addColumn<int>("frame");
        QTest::addColumn<bool>("ok");
        QTest::newRow("zero") << 0 << false;
        QTest::newRow("negative") << -5 << false;
        QTest::newRow("first") << 1 << true;
        QTest::newRow("last") << 99 << true;
        QTest::newRow("past end") << 100 << false;
        QTest::newRow("duplicate") << 50 << false;
        QTest::newRow("middle") << 49 << true;
    }
    void validation()
    {
        QFETCH(int, frame);
        QFETCH(bool, ok);
        CutList l(100);
        l.insert(confirmed(50));
        QCOMPARE(l.canInsert(frame).isEmpty(), ok);
    }

    void moveStaysBetweenNeighbours()
    {
        CutList l(100);
        l.insert(confirmed(20));
        l.insert(confirmed(50));
        l.insert(confirmed(80));
        QVERIFY(l.canMove(50, 21, 1).isEmpty());
        QVERIFY(l.canMove(50, 79, 1).isEmpty());
        QVERIFY(!l.canMove(50, 20, 1).isEmpty());   // onto a cut
        QVERIFY(!l.canMove(50, 10, 1).isEmpty());   // past a neighbour
        QVERIFY(!l.canMove(50, 100, 1).isEmpty());  // out of range
        QVERIFY(!l.canMove(51, 60, 1).isEmpty());   // no cut there
        QCOMPARE(l.clampMoveTarget(1, 5, 1), 21);
        QCOMPARE(l.clampMoveTarget(1, 95, 1), 79);
        QCOMPARE(l.clampMoveTarget(2, 200, 1), 99);
        QCOMPARE(l.clampMoveTarget(0, -3, 1), 1);
        QCOMPARE(l.clampMoveTarget(3, 40, 1), 40); // not a cut: where asked
        // With a minimum clip the cut stops that far from its neighbours, and canMove() says how far it may go.
        QCOMPARE(l.clampMoveTarget(1, 75, 10), 70);
        QCOMPARE(l.clampMoveTarget(1, 25, 10), 30);
        QCOMPARE(l.clampMoveTarget(2, 99, 10), 90);
        QVERIFY(l.canMove(50, 70, 10).isEmpty());
        const QString tooClose = l.canMove(50, 75, 10);
        QVERIFY2(tooClose.contains(QStringLiteral("frame 70")), qPrintable(tooClose));
        QVERIFY2(tooClose.contains(QStringLiteral("at least 10 frame")), qPrintable(tooClose));
        // 30 apart from both neighbours with a minimum of 30: it cannot move either way, and says so.
        QCOMPARE(l.clampMoveTarget(1, 55, 30), 50);
        const QString stuck = l.canMove(50, 55, 30);
        QVERIFY2(stuck.contains(QStringLiteral("cut at frame 50 cannot move")), qPrintable(stuck));
        QVERIFY(!l.canMove(50, 45, 30).isEmpty());
    }

    void insertSplitsKeepingLabel()
    {
        CutList l(100);
        l.setClipLabel(0, QStringLiteral("walk"));
        l.setClipExcluded(0, true);
        l.insert(confirmed(40));
        QCOMPARE(l.clip(0).label, QStringLiteral("walk"));
        QCOMPARE(l.clip(1).label, QStringLiteral("walk"));
        QVERIFY(l.clip(1).excluded);
    }

    void removeMergesAndRestoreUndoes()
    {
        CutList l(100);
        l.insert(confirmed(40));
        l.setClipLabel(0, QStringLiteral("walk"));
        l.setClipLabel(1, QStringLiteral("kick"));
        l.setClipExcluded(1, true);
        const CutList before = l;
        const CutList::Removed r = l.remove(0);
        QCOMPARE(l.clipCount(), 1);
        QCOMPARE(l.clip(0).label, QStringLiteral("walk"));
        QVERIFY(!l.clip(0).excluded);
        l.restore(r);
        QCOMPARE(l, before);

        // an unlabelled left clip takes the right one's label
        CutList m(100);
        m.insert(confirmed(40));
        m.setClipLabel(1, QStringLiteral("kick"));
        m.remove(0);
        QCOMPARE(m.clip(0).label, QStringLiteral("kick"));
    }

    void withCandidatesKeepsConfirmedAndLabels()
    {
        CutList l(1000);
        l.insert(confirmed(300));
        l.insert(candidate(600));
        l.setClipLabel(0, QStringLiteral("a"));
        l.setClipLabel(1, QStringLiteral("b"));
        l.setClipLabel(2, QStringLiteral("c"));
        CandidateList cands;
        for (int f : {100, 300, 700, 999, 1000, 0}) {
            Candidate c;
            c.frame = f;
            cands.push_back(c);
        }
        const CutList out = l.withCandidates(cands);
        QVERIFY(out.isValid());
        QCOMPARE(out.cutFrames(), (std::vector<int>{100, 300, 700, 999}));
        QVERIFY(out.cut(1).isConfirmed());  // the confirmed 300 wins over the candidate
        QVERIFY(!out.cut(0).isConfirmed());
        QCOMPARE(out.clip(0).label, QString());             // [0,99]: 100 of a's 300 frames
        QCOMPARE(out.clip(1).label, QStringLiteral("a"));  // [100,299]: the other 200
        QCOMPARE(out.clip(2).label, QStringLiteral("b"));  // [300,699]: all of b (and 100 of c)
        QCOMPARE(out.clip(3).label, QStringLiteral("c"));  // [700,998]: 299 of c's 400
        QCOMPARE(out.clip(4).label, QString());
    }

    /** A label goes to the piece holding most of the labelled frames, wherever the new cuts fall. */
    void redetectionGivesTheLabelToTheLargerPiece()
    {
        CutList l(2000);
        l.insert(confirmed(505));
        l.insert(candidate(1213));
        l.setClipLabel(1, QStringLiteral("Twist")); // 505-1212
        CandidateList cands;
        for (int f : {421, 600, 1213}) {
            Candidate c;
            c.frame = f;
            cands.push_back(c);
        }
        const CutList out = l.withCandidates(cands); // clips 0-420, 421-504, 505-599, 600-1212, 1213-
        QCOMPARE(out.cutFrames(), (std::vector<int>{421, 505, 600, 1213}));
        QCOMPARE(out.clip(2).label, QString());
        QCOMPARE(out.clip(3).label, QStringLiteral("Twist"));
        // A boundary that moved keeps the labels on both sides.
        CutList two(1000);
        two.insert(candidate(500));
        two.setClipLabel(0, QStringLiteral("walk"));
        two.setClipLabel(1, QStringLiteral("run"));
        Candidate moved;
        moved.frame = 700;
        const CutList shifted = two.withCandidates({moved});
        QCOMPARE(shifted.clip(0).label, QStringLiteral("walk"));
        QCOMPARE(shifted.clip(1).label, QStringLiteral("run"));
    }

    void setFrameCountDropsCuts()
    {
        CutList l(100);
        l.insert(confirmed(30));
        l.insert(confirmed(70));
        QCOMPARE(l.setFrameCount(50), 1);
        QCOMPARE(l.cutFrames(), std::vector<int>{30});
        QVERIFY(l.isValid());
        QCOMPARE(l.clipLast(1), 49);
    }

    void fromCutsSortsAndFilters()
    {
        const CutList l = CutList::fromCuts(100, {confirmed(70), confirmed(10), confirmed(0), confirmed(10), confirmed(150)});
        QCOMPARE(l.cutFrames(), (std::vector<int>{10, 70}));
        QVERIFY(l.isValid());
        QCOMPARE(l.clipCount(), 3);
    }

    /** Thousands of cuts against a std::set reference: lookups agree, no invariant breaks. */
    void randomAgainstReference()
    {
        QRandomGenerator rng(1234);
        const int frames = 200000;
        CutList l(frames);
        std::set<int> ref;
        for (int step = 0; step < 20000; ++step) {
            const int f = static_cast<int>(rng.bounded(frames + 2)) - 1;
            if (rng.bounded(3) != 0) {
                const bool ok = l.canInsert(f).isEmpty();
                QCOMPARE(ok, f >= 1 && f < frames && !ref.count(f));
                if (ok) {
                    l.insert(confirmed(f));
                    ref.insert(f);
                }
            } else if (!ref.empty()) {
                auto it = ref.lower_bound(f);
                if (it == ref.end())
                    it = ref.begin();
                l.remove(l.indexOf(*it));
                ref.erase(it);
            }
        }
        QString why;
        QVERIFY2(l.isValid(&why), qPrintable(why));
        QCOMPARE(l.cutFrames(), std::vector<int>(ref.begin(), ref.end()));
        for (int k = 0; k < 2000; ++k) {
            const int f = static_cast<int>(rng.bounded(frames));
            const int expected = static_cast<int>(std::distance(ref.begin(), ref.upper_bound(f)));
            QCOMPARE(l.clipAt(f), expected);
            QVERIFY(l.clip(expected).contains(f));
        }
    }
};

QTEST_GUILESS_MAIN(TestCutList)
#include "tst_cutlist.moc"
