// SPDX-License-Identifier: GPL-3.0-or-later
// Property test: thousands of random edits on a real take. After every
// step the invariants hold (a loop range always inside its clip) and a mirror kept up to
// date only from the document's fine-grained signals (as an item model would be: cuts,
// clips and their loop ranges) equals the document; undoing everything restores every
// intermediate state exactly, loop ranges included, redoing everything the end.

#include "document/motiondocument.h"
#include "project/projectio.h"
#include "documenttesthelpers.h"
#include "timelimits.h"

#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** What a cut model + clip model would hold if they only listened to signals. */
class Mirror : public QObject {
public:
    std::vector<int> cuts;
    int clips = 0;
    std::vector<LoopRange> loops;  ///< per clip, as clipInserted / clipRemoved / clipLoopChanged say
    QString error;

    explicit Mirror(MotionDocument *d)
        : mDoc(d)
    {
        rebuild();
        connect(d, &MotionDocument::cutInserted, this, [this](int i) {
            if (i < 0 || i > static_cast<int>(cuts.size()))
                return fail(QStringLiteral("cutInserted(%1) out of range").arg(i));
            cuts.insert(cuts.begin() + i, mDoc->cut(i).frame);
        });
        connect(d, &MotionDocument::cutRemoved, this, [this](int i) {
            if (i < 0 || i >= static_cast<int>(cuts.size()))
                return fail(QStringLiteral("cutRemoved(%1) out of range").arg(i));
            cuts.erase(cuts.begin() + i);
        });
        connect(d, &MotionDocument::cutMoved, this, [this](int i, int from, int to) {
            if (i < 0 || i >= static_cast<int>(cuts.size()) || cuts[static_cast<size_t>(i)] != from)
                return fail(QStringLiteral("cutMoved(%1, %2, %3) does not match the mirror").arg(i).arg(from).arg(to));
            cuts[static_cast<size_t>(i)] = to;
        });
        connect(d, &MotionDocument::clipInserted, this, [this](int i) {
            if (i < 0 || i > clips)
                return fail(QStringLiteral("clipInserted(%1) out of range").arg(i));
            ++clips;
            loops.insert(loops.begin() + i, mDoc->clip(i).loop);
        });
        connect(d, &MotionDocument::clipRemoved, this, [this](int i) {
            if (i < 0 || i >= clips)
                return fail(QStringLiteral("clipRemoved(%1) out of range").arg(i));
            --clips;
            loops.erase(loops.begin() + i);
        });
        connect(d, &MotionDocument::clipLoopChanged, this, [this](int i) {
            if (i < 0 || i >= static_cast<int>(loops.size()))
                return fail(QStringLiteral("clipLoopChanged(%1) out of range").arg(i));
            loops[static_cast<size_t>(i)] = mDoc->clip(i).loop;
        });
        connect(d, &MotionDocument::cutsReplaced, this, &Mirror::rebuild);
        connect(d, &MotionDocument::reset, this, &Mirror::rebuild);
    }
    void rebuild()
    {
        cuts = mDoc->cutList().cutFrames();
        clips = mDoc->clipCount();
        loops.clear();
        for (int i = 0; i < clips; ++i)
            loops.push_back(mDoc->clip(i).loop);
    }

private:
    void fail(const QString &why)
    {
        if (error.isEmpty())
            error = why;
    }
    MotionDocument *mDoc;
};

QString checkInvariants(const MotionDocument &doc, const Mirror &mirror)
{
    QString why;
    if (!doc.cutList().isValid(&why))
        return why;
    if (!mirror.error.isEmpty())
        return mirror.error;
    if (mirror.cuts != doc.cutList().cutFrames())
        return QStringLiteral("signal mirror has %1 cuts, document %2").arg(mirror.cuts.size()).arg(doc.cutCount());
    if (mirror.clips != doc.clipCount())
        return QStringLiteral("signal mirror has %1 clips, document %2").arg(mirror.clips).arg(doc.clipCount());
    for (int i = 0; i < doc.clipCount(); ++i)
        if (mirror.loops[static_cast<size_t>(i)] != doc.clip(i).loop)
            return QStringLiteral("signal mirror has loop %1-%2 for clip %3, document %4-%5")
                .arg(mirror.loops[static_cast<size_t>(i)].first).arg(mirror.loops[static_cast<size_t>(i)].last).arg(i)
                .arg(doc.clip(i).loop.first).arg(doc.clip(i).loop.last);
    // clips tile the take without gaps
    int next = 0;
    for (int i = 0; i < doc.clipCount(); ++i) {
        const Clip c = doc.clip(i);
        if (c.first != next || c.last < c.first)
            return QStringLiteral("clip %1 is [%2, %3], expected to start at %4").arg(i).arg(c.first).arg(c.last).arg(next);
        next = c.last + 1;
    }
    if (next != doc.frameCount())
        return QStringLiteral("clips end at %1, take has %2 frames").arg(next).arg(doc.frameCount());
    return {};
}

} // namespace

class TestEditProperty : public QObject {
    Q_OBJECT
private:
    TakeData mTake;

private slots:
    void initTestCase()
    {
        LoadError error;
        QVERIFY2(loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), mTake, error, true),
                 qPrintable(error.toString()));
        QVERIFY(mTake.features);
        QVERIFY(mTake.cuts.cutCount() > 3);
        qInfo("13_29: %d frames, %d detected candidates", mTake.cuts.frameCount(), mTake.cuts.cutCount());
    }

    void randomEditSequences()
    {
        static const QStringList vocabulary{QString(), "walk", "run", "kick", "punch", "jump", "\u8d70"};
        QRandomGenerator rng(20261213u);
        const int frames = mTake.cuts.frameCount();
        int pushed = 0;
        int refused = 0;
        int loopsCleared = 0;  // cut edits that cleared a loop range (their notice says so)
        QElapsedTimer timer;
        timer.start();
        for (int seq = 0; seq < 60; ++seq) {
            MotionDocument doc(mTake);
            Mirror mirror(&doc);
            std::vector<CutList> states{doc.cutList()};
            std::vector<DetectionParams> params{doc.detectionParams()};
            for (int step = 0; step < 120; ++step) {
                const int before = doc.undoStack()->index();
                const int n = doc.cutCount();
                const int anyFrame = static_cast<int>(rng.bounded(frames + 4)) - 2;
                const int someCut = n > 0 ? doc.cut(static_cast<int>(rng.bounded(n))).frame : anyFrame;
                const int someClip = static_cast<int>(rng.bounded(doc.clipCount() + 1)) - (rng.bounded(10) == 0 ? 1 : 0);
                EditResult r;
                switch (rng.bounded(13)) {
                case 0: case 1:
                    r = doc.insertCut(anyFrame);
                    break;
                case 2:
                    r = doc.removeCut(rng.bounded(4) ? someCut : anyFrame);
                    break;
                case 3: {
                    // a drag of 1-6 mouse moves, sometimes back to the start, sometimes cancelled
                    const int drag = doc.newDragId();
                    int at = someCut;
                    const int moves = 1 + static_cast<int>(rng.bounded(6));
                    for (int m = 0; m < moves && doc.indexOfCut(at) >= 0; ++m) {
                        int to = at + static_cast<int>(rng.bounded(41)) - 20;
                        if (m == moves - 1 && rng.bounded(4) == 0)
                            to = someCut;
                        to = doc.clampMoveTarget(doc.indexOfCut(at), to);
                        if (doc.moveCut(at, to, drag).ok())
                            at = to;
                    }
                    if (rng.bounded(5) == 0)
                        doc.cancelDrag(drag);
                    else
                        doc.finishDrag(drag);
                    r = EditResult::success();
                    break;
                }
                case 4:
                    r = doc.moveCut(someCut, anyFrame);   // unconstrained: often refused
                    break;
                case 5: {
                    QList<int> sel;
                    for (int k = 0; k < 3; ++k)
                        sel << (n > 0 ? doc.cut(static_cast<int>(rng.bounded(n))).frame : anyFrame);
                    r = doc.confirmCuts(sel, rng.bounded(4) ? CutState::Confirmed : CutState::Candidate);
                    break;
                }
                case 6:
                    r = doc.setClipLabel(someClip, vocabulary[static_cast<int>(rng.bounded(vocabulary.size()))]);
                    break;
                case 7:
                    r = doc.setClipExcluded(someClip, rng.bounded(2));
                    break;
                case 8:
                    r = rng.bounded(2) ? doc.splitClip(anyFrame)
                                       : doc.removeCutsInRange(anyFrame, anyFrame + static_cast<int>(rng.bounded(frames / 8)));
                    break;
                case 9: {
                    DetectionParams p = doc.detectionParams();
                    p.param = rng.bounded(100) / 100.0;
                    p.cutoffHz = 0.2 + rng.bounded(20) / 10.0;
                    r = doc.setDetectionParams(p, rng.bounded(3) != 0, rng.bounded(2) ? 5 : -1);
                    if (rng.bounded(2))
                        doc.finishParamsChange(5);
                    break;
                }
                case 10:
                    r = doc.applyDetection();
                    break;
                case 11: case 12: {
                    // Loop ranges, so that cut edits keep meeting them: mostly a range inside a
                    // clip (some reaching its ends), sometimes a clear or an invalid one.
                    const int clip = std::clamp(someClip, 0, doc.clipCount() - 1);
                    const Clip c = doc.clip(clip);
                    LoopRange loop;
                    if (rng.bounded(6) != 0 && c.frameCount() >= 2) {
                        loop.first = c.first + static_cast<int>(rng.bounded(c.frameCount() / 2 + 1));
                        loop.last = rng.bounded(4) == 0 ? c.last : loop.first + 1 + static_cast<int>(rng.bounded(std::max(1, c.last - loop.first)));
                        loop.last = std::min(loop.last, c.last + (rng.bounded(10) == 0 ? 5 : 0));
                        loop.cycles = static_cast<int>(rng.bounded(4));
                    }
                    r = doc.setClipLoop(clip, loop);
                    break;
                }
                }
                if (r.ok() && r.notice.contains(QStringLiteral("cleared")))
                    ++loopsCleared;
                const QString bad = checkInvariants(doc, mirror);
                QVERIFY2(bad.isEmpty(), qPrintable(QStringLiteral("sequence %1 step %2: %3").arg(seq).arg(step).arg(bad)));
                if (!r.ok()) {
                    ++refused;
                    QVERIFY(!r.reason.isEmpty());
                    QCOMPARE(doc.undoStack()->index(), before);
                    QCOMPARE(doc.cutList(), states.back());
                    continue;
                }
                // An edit either added one entry, or (merged / obsolete drag) changed the top one.
                const int after = doc.undoStack()->index();
                QVERIFY(after >= before - 1 && after <= before + 1);
                if (after == before - 1)   // an obsolete drag: back to the state before it
                    QCOMPARE(doc.cutList(), states[static_cast<size_t>(after)]);
                states.resize(static_cast<size_t>(after));
                params.resize(static_cast<size_t>(after));
                states.push_back(doc.cutList());
                params.push_back(doc.detectionParams());
                QCOMPARE(static_cast<int>(states.size()), after + 1);
                ++pushed;
            }
            // undo everything, checking each intermediate state
            const CutList end = doc.cutList();
            const DetectionParams endParams = doc.detectionParams();
            for (int i = doc.undoStack()->index(); i > 0; --i) {
                doc.undoStack()->undo();
                QVERIFY2(doc.cutList() == states[static_cast<size_t>(i - 1)],
                         qPrintable(QStringLiteral("sequence %1: undo to %2 differs").arg(seq).arg(i - 1)));
                QCOMPARE(doc.detectionParams(), params[static_cast<size_t>(i - 1)]);
                QVERIFY(checkInvariants(doc, mirror).isEmpty());
            }
            QCOMPARE(doc.cutList(), mTake.cuts);
            QCOMPARE(doc.detectionParams(), mTake.params);
            QVERIFY(!doc.isModified());
            while (doc.undoStack()->canRedo()) {
                doc.undoStack()->redo();
                QVERIFY(checkInvariants(doc, mirror).isEmpty());
            }
            QCOMPARE(doc.cutList(), end);
            QCOMPARE(doc.detectionParams(), endParams);
        }
        qInfo("%d edits applied, %d refused, %d cleared a loop range, %lld ms", pushed, refused, loopsCleared, timer.elapsed());
        QVERIFY(loopsCleared > 50);
        QVERIFY(pushed > 4000);
        QVERIFY(refused > 200);
    }

    /** Thousands of cuts: the document stays fast (no quadratic steps). */
    void thousandsOfCuts()
    {
        MotionDocument doc(syntheticTake(500000));
        QElapsedTimer timer;
        timer.start();
        for (int f = 50; f < 500000; f += 50)
            QVERIFY(doc.insertCut(f).ok());
        QCOMPARE(doc.cutCount(), 9999);
        for (int i = 0; i < 5000; ++i)
            QCOMPARE(doc.clipAt(i * 97), (i * 97) / 50);
        QVERIFY(doc.removeCutsInRange(0, 250000).ok());
        QCOMPARE(doc.cutCount(), 4999);
        doc.undoStack()->undo();
        QCOMPARE(doc.cutCount(), 9999);
        qInfo("10k inserts + 5k range removal + undo: %lld ms", timer.elapsed());
        QVERIFY(timer.elapsed() < mocapcut::testing::timeLimitMs(10000));
    }
};

QTEST_GUILESS_MAIN(TestEditProperty)
#include "tst_editproperty.moc"
