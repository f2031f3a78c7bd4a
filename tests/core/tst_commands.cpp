// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands/commandids.h"
#include "commands/commandtext.h"
#include "commands/macroguard.h"
#include "commands/movecutcommand.h"
#include "analysis/bonemappresets.h"
#include "document/motiondocument.h"
#include "i18n/translationmanager.h"
#include "project/projectio.h"
#include "documenttesthelpers.h"
#include "undoroundtrip.h"

#include <QSignalSpy>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {
std::vector<int> frames(const MotionDocument &d) { return d.cutList().cutFrames(); }
QStringList labels(const MotionDocument &d)
{
    QStringList out;
    for (const ClipAttributes &a : d.cutList().allClipAttributes())
        out << a.label + (a.excluded ? QStringLiteral("[x]") : QString());
    return out;
}
void label(MotionDocument &doc, const QStringList &names)
{
    for (int i = 0; i < names.size(); ++i)
        if (!names[i].isEmpty())
            QVERIFY(doc.setClipLabel(i, names[i]).ok());
    doc.undoStack()->clear();
}
}

class TestCommands : public QObject {
    Q_OBJECT
private slots:
    void insertCut()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        label(doc, {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.insertCut(400); });
        QVERIFY(trip.ok);
        QCOMPARE(trip.editSignals, (QStringList{"cutAboutToBeInserted(1)", "clipAboutToBeInserted(2)", "cutInserted(1)",
                                                "clipInserted(2)", "clipRangeChanged(1)"}));
        QCOMPARE(trip.undoSignals, (QStringList{"cutAboutToBeRemoved(1)", "clipAboutToBeRemoved(2)", "cutRemoved(1)",
                                                "clipRemoved(2)", "clipRangeChanged(1)"}));
        QCOMPARE(trip.redoSignals, trip.editSignals);
        QCOMPARE(frames(doc), (std::vector<int>{200, 400, 600}));
        QCOMPARE(labels(doc), (QStringList{"a", "b", "b", "c"}));
        QVERIFY(doc.cut(1).isConfirmed());
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Insert cut at frame 400"));
    }

    /** The round-trip check itself fails when undo leaves something of the edit behind. */
    void undoRoundTripCatchesWhatUndoMisses()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        // The rename is not an undo entry: after undo the saved form still has the new name.
        QEXPECT_FAIL("", "the rename outlives the undo", Continue);
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] {
            const EditResult r = doc.insertCut(400);
            doc.setName(QStringLiteral("renamed"));
            return r;
        });
        QVERIFY(!trip.ok);
        QCOMPARE(frames(doc), (std::vector<int>{200, 600}));  // it stopped after the undo
    }

    void invalidEditsPushNothing_data()
    {
        QTest::addColumn<QString>("edit");
        QTest::addColumn<int>("a");
        QTest::addColumn<int>("b");
        QTest::addColumn<QString>("reason");
        QTest::newRow("insert at 0") << "insert" << 0 << 0 << "outside the take";
        QTest::newRow("insert past end") << "insert" << 1000 << 0 << "outside the take";
        QTest::newRow("insert duplicate") << "insert" << 600 << 0 << "already a cut at frame 600";
        QTest::newRow("remove missing") << "remove" << 601 << 0 << "no cut at frame 601";
        QTest::newRow("move onto cut") << "move" << 200 << 600 << "already a cut at frame 600";
        QTest::newRow("move past neighbour") << "move" << 200 << 700 << "cannot pass the cut at frame 600";
        QTest::newRow("move missing") << "move" << 201 << 300 << "no cut at frame 201";
        QTest::newRow("move out of range") << "move" << 600 << 1000 << "outside the take";
        QTest::newRow("label missing clip") << "label" << 3 << 0 << "no clip 4";
        QTest::newRow("label same") << "label" << 0 << 0 << "already has this label";
        QTest::newRow("exclude missing clip") << "exclude" << -1 << 0 << "no clip 0";
        QTest::newRow("include included") << "include" << 0 << 0 << "already included";
        QTest::newRow("split on cut") << "split" << 200 << 0 << "already a cut";
        QTest::newRow("range empty") << "range" << 300 << 500 << "no cuts between frames 300 and 500";
        QTest::newRow("confirm missing") << "confirm" << 300 << 0 << "no cut at frame 300";
        QTest::newRow("confirm confirmed") << "confirm" << 200 << 0 << "already confirmed";
    }
    void invalidEditsPushNothing()
    {
        QFETCH(QString, edit);
        QFETCH(int, a);
        QFETCH(int, b);
        QFETCH(QString, reason);
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        const CutList before = doc.cutList();
        SignalLog log(&doc);
        EditResult r;
        if (edit == "insert")
            r = doc.insertCut(a);
        else if (edit == "remove")
            r = doc.removeCut(a);
        else if (edit == "move")
            r = doc.moveCut(a, b);
        else if (edit == "label")
            r = doc.setClipLabel(a, QString());
        else if (edit == "exclude")
            r = doc.setClipExcluded(a, true);
        else if (edit == "include")
            r = doc.setClipExcluded(a, false);
        else if (edit == "split")
            r = doc.splitClip(a);
        else if (edit == "range")
            r = doc.removeCutsInRange(a, b);
        else if (edit == "confirm")
            r = doc.confirmCuts({a});
        QVERIFY(!r.ok());
        QVERIFY2(r.reason.contains(reason), qPrintable(r.reason));
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.cutList(), before);
        QVERIFY(log.entries.isEmpty());
        QVERIFY(!doc.isModified());
    }

    void removeCutRestoresLabels()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        label(doc, {QString(), QStringLiteral("kick"), QStringLiteral("c")});
        QVERIFY(doc.setClipExcluded(0, true).ok());
        doc.undoStack()->clear();
        QCOMPARE(labels(doc), (QStringList{"[x]", "kick", "c"}));

        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.removeCut(200); });
        QVERIFY(trip.ok);
        // left was unlabelled and excluded, right "kick" and included -> merged "kick", included
        QCOMPARE(labels(doc), (QStringList{"kick", "c"}));
        QCOMPARE(trip.editSignals, (QStringList{"cutAboutToBeRemoved(0)", "clipAboutToBeRemoved(1)", "cutRemoved(0)",
                                                "clipRemoved(1)", "clipRangeChanged(0)", "clipLabelChanged(0)",
                                                "clipExcludedChanged(0)"}));
        QCOMPARE(trip.undoSignals, (QStringList{"cutAboutToBeInserted(0)", "clipAboutToBeInserted(1)", "cutInserted(0)",
                                                "clipInserted(1)", "clipRangeChanged(0)", "clipLabelChanged(0)",
                                                "clipExcludedChanged(0)"}));
    }

    void moveCutConfirmsAndKeepsLabels()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}, CutState::Candidate));
        label(doc, {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
        QVERIFY(!doc.cut(1).isConfirmed());
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.moveCut(600, 650); });
        QVERIFY(trip.ok);
        QCOMPARE(trip.editSignals, (QStringList{"cutMoved(1,600,650)", "clipRangeChanged(1)", "clipRangeChanged(2)",
                                                "cutStateChanged(1)"}));
        QCOMPARE(trip.undoSignals, (QStringList{"cutMoved(1,650,600)", "clipRangeChanged(1)", "clipRangeChanged(2)",
                                                "cutStateChanged(1)"}));
        QCOMPARE(frames(doc), (std::vector<int>{200, 650}));
        QVERIFY(doc.cut(1).isConfirmed());
        QVERIFY(!doc.cut(0).isConfirmed());
        QCOMPARE(labels(doc), (QStringList{"a", "b", "c"}));
        QCOMPARE(doc.clip(1).last, 649);
    }

    void dragMergesIntoOneEntry()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}, CutState::Candidate));
        const CutList before = doc.cutList();
        const int drag = doc.newDragId();
        int at = 600;
        for (int f : {610, 620, 640, 630}) {
            QVERIFY(doc.moveCut(at, f, drag).ok());
            at = f;
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Move cut from frame 600 to 630"));
        doc.finishDrag(drag);
        const CutList after = doc.cutList();
        QCOMPARE(frames(doc), (std::vector<int>{200, 630}));

        // a second drag of the same cut is a separate entry
        const int drag2 = doc.newDragId();
        QVERIFY(doc.moveCut(630, 500, drag2).ok());
        doc.finishDrag(drag2);
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), after);
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);
        doc.undoStack()->redo();
        QCOMPARE(doc.cutList(), after);

        // after finishDrag, pushing with the old id does not merge
        QVERIFY(doc.moveCut(630, 631, drag).ok());
        QCOMPARE(doc.undoStack()->count(), 2);
    }

    void dragBackToStartLeavesNoEntry()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}, CutState::Candidate));
        QVERIFY(doc.insertCut(800).ok());
        const CutList before = doc.cutList();
        const int drag = doc.newDragId();
        QVERIFY(doc.moveCut(600, 640, drag).ok());
        QVERIFY(doc.moveCut(640, 580, drag).ok());
        QVERIFY(doc.moveCut(580, 600, drag).ok());
        doc.finishDrag(drag);
        QCOMPARE(doc.undoStack()->count(), 1);  // only the insert
        QCOMPARE(doc.cutList(), before);        // the candidate is a candidate again
        QVERIFY(!doc.cut(1).isConfirmed());
        // a press-and-release without motion pushes nothing either
        QVERIFY(doc.moveCut(600, 600, doc.newDragId()).ok());
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void escapeRestoresDragStart()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}, CutState::Candidate));
        QVERIFY(doc.insertCut(800).ok());
        const CutList before = doc.cutList();
        SignalLog log(&doc);
        const int drag = doc.newDragId();
        QVERIFY(doc.moveCut(600, 650, drag).ok());
        QVERIFY(doc.moveCut(650, 700, drag).ok());
        log.take();
        doc.cancelDrag(drag);
        QCOMPARE(doc.cutList(), before);
        QCOMPARE(log.take().first(), QStringLiteral("cutMoved(1,700,600)"));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->index(), 1);
        QVERIFY(!doc.undoStack()->canRedo());
        // cancelling a drag that was already finished does nothing
        const int drag2 = doc.newDragId();
        QVERIFY(doc.moveCut(600, 610, drag2).ok());
        doc.finishDrag(drag2);
        doc.cancelDrag(drag2);
        QCOMPARE(frames(doc), (std::vector<int>{200, 610, 800}));
    }

    void confirmCuts()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600, 800}, CutState::Candidate));
        QVERIFY(doc.confirmCuts({600}).ok());
        doc.undoStack()->clear();
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.confirmCuts({800, 200, 600}); });
        QVERIFY(trip.ok);
        // 600 was already confirmed
        QCOMPARE(trip.editSignals.filter(QStringLiteral("cutStateChanged")), (QStringList{"cutStateChanged(0)", "cutStateChanged(2)"}));
        for (int i = 0; i < 3; ++i)
            QVERIFY(doc.cut(i).isConfirmed());
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Confirm 3 cut(s)"));
        // and back to candidates
        QVERIFY(doc.confirmCuts({200}, CutState::Candidate).ok());
        QVERIFY(!doc.cut(0).isConfirmed());
    }

    void setClipLabelAndExcluded()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        const UndoRoundTrip label = checkUndoRoundTrip(doc, [&] { return doc.setClipLabel(1, QStringLiteral("  walk ")); });
        QVERIFY(label.ok);
        QCOMPARE(doc.clip(1).label, QStringLiteral("walk"));  // trimmed
        QCOMPARE(label.editSignals, QStringList{"clipLabelChanged(1)"});
        QCOMPARE(label.undoSignals, QStringList{"clipLabelChanged(1)"});
        const UndoRoundTrip exclude = checkUndoRoundTrip(doc, [&] { return doc.setClipExcluded(2, true); });
        QVERIFY(exclude.ok);
        QCOMPARE(exclude.editSignals, QStringList{"clipExcludedChanged(2)"});
        QCOMPARE(exclude.undoSignals, QStringList{"clipExcludedChanged(2)"});
        QVERIFY(doc.clip(2).excluded);
        QCOMPARE(doc.clip(1).label, QStringLiteral("walk"));
    }

    /** The clip-value commands (one template) name the clip and the value in their undo text, and never merge. */
    void clipValueUndoTexts()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        QVERIFY(doc.setClipLabel(0, QStringLiteral("walk")).ok());
        QVERIFY(doc.setClipLabel(0, QStringLiteral("run")).ok());  // the same clip again: its own entry
        QVERIFY(doc.setClipLabel(0, QString()).ok());
        QVERIFY(doc.setClipExcluded(2, true).ok());
        QVERIFY(doc.setClipExcluded(2, false).ok());
        QVERIFY(doc.setClipLoop(1, {300, 500}).ok());
        QVERIFY(doc.setClipLoop(1, {}).ok());
        const QStringList expected{QStringLiteral("Label clip 1 \u201cwalk\u201d"), QStringLiteral("Label clip 1 \u201crun\u201d"),
                                   QStringLiteral("Clear label of clip 1"), QStringLiteral("Exclude clip 3 from export"),
                                   QStringLiteral("Include clip 3 in export"), QStringLiteral("Loop clip 2 over frames 300-500"),
                                   QStringLiteral("Clear the loop of clip 2")};
        QCOMPARE(doc.undoStack()->count(), int(expected.size()));
        for (int i = 0; i < doc.undoStack()->count(); ++i)
            QCOMPARE(doc.undoStack()->text(i), expected[i]);
        QCOMPARE(doc.undoStack()->command(0)->id(), commandId(CommandId::SetClipLabel));
        QCOMPARE(doc.undoStack()->command(3)->id(), commandId(CommandId::SetClipExcluded));
        QCOMPARE(doc.undoStack()->command(5)->id(), commandId(CommandId::SetClipLoop));
        // Undo walks back through every value: the label of clip 1 was "walk" before "run".
        doc.undoStack()->setIndex(2);
        QCOMPARE(doc.clip(0).label, QStringLiteral("run"));
        doc.undoStack()->setIndex(1);
        QCOMPARE(doc.clip(0).label, QStringLiteral("walk"));
        doc.undoStack()->setIndex(0);
        QVERIFY(doc.clip(0).label.isEmpty());
    }

    void splitClip()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        label(doc, {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.splitClip(300); });
        QVERIFY(trip.ok);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Split clip 2 at frame 300"));
        QCOMPARE(labels(doc), (QStringList{"a", "b", "b", "c"}));
        QCOMPARE(trip.editSignals.first(), QStringLiteral("cutAboutToBeInserted(1)"));
    }

    void removeCutsInRange()
    {
        MotionDocument doc(syntheticTake(1000, {100, 200, 300, 400, 500}));
        label(doc, {"a", "b", "c", "d", "e", "f"});
        // A reversed range is accepted.
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.removeCutsInRange(400, 150); });
        QVERIFY(trip.ok);
        QCOMPARE(trip.editSignals.filter(QStringLiteral("cutRemoved")).size(), 3);
        QCOMPARE(frames(doc), (std::vector<int>{100, 500}));
        QCOMPARE(labels(doc), (QStringList{"a", "b", "f"}));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Remove 3 cut(s) between frames 150 and 400"));
    }

    void applyDetectionKeepsConfirmed()
    {
        MotionDocument doc(syntheticTake(1000, {200, 600}, CutState::Candidate));
        QVERIFY(doc.confirmCuts({600}).ok());
        label(doc, {"a", "b", "c"});
        QVERIFY(doc.setClipExcluded(2, true).ok());
        doc.undoStack()->clear();
        auto out = std::make_shared<DetectionOutput>();
        out->filtered.assign(1000, 1.0f);
        for (int f : {100, 450, 600, 900}) {
            Candidate c;
            c.frame = f;
            c.detector = QStringLiteral("swing");
            c.ratio = 0.1f;
            out->candidates.push_back(c);
        }
        QSignalSpy outputSpy(&doc, &MotionDocument::detectionOutputChanged);
        const UndoRoundTrip trip = checkUndoRoundTrip(doc, [&] { return doc.applyDetection(out); });
        QVERIFY(trip.ok);
        QCOMPARE(trip.editSignals, (QStringList{"cutsAboutToBeReplaced", "cutsReplaced", "candidatesReplaced"}));
        QCOMPARE(outputSpy.count(), 3);  // applied, undone, redone
        QCOMPARE(frames(doc), (std::vector<int>{100, 450, 600, 900}));
        QVERIFY(!doc.cut(0).isConfirmed());
        QVERIFY(doc.cut(2).isConfirmed());            // the confirmed cut stays (and is not doubled)
        QCOMPARE(doc.cut(1).evidence.ratio, 0.1f);    // candidates carry their evidence
        // By each new clip's middle frame, but a split clip's label stays with its first part only.
        QCOMPARE(labels(doc), (QStringList{"a", "b", "", "c[x]", ""}));
        QCOMPARE(doc.detection().get(), out.get());
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();  // the chart's detection output goes with it (not in the project file)
        QVERIFY(!doc.detection());
        doc.undoStack()->redo();
        QCOMPARE(doc.detection().get(), out.get());
    }

    void setDetectionParamsMergesWhileSliding()
    {
        MotionDocument doc(syntheticTake(1000));
        const DetectionParams start = doc.detectionParams();
        QSignalSpy spy(&doc, &MotionDocument::detectionParamsChanged);
        DetectionParams p = start;
        const int slider = 7;
        for (double v : {0.4, 0.3, 0.2}) {
            p.param = v;
            QVERIFY(doc.setDetectionParams(p, false, slider).ok());
        }
        doc.finishParamsChange(slider);
        QCOMPARE(spy.count(), 3);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.detectionParams().param, 0.2);
        doc.undoStack()->undo();
        QCOMPARE(doc.detectionParams(), start);
        doc.undoStack()->redo();
        QCOMPARE(doc.detectionParams().param, 0.2);
        // a committed slide does not merge with the next one
        p.param = 0.9;
        QVERIFY(doc.setDetectionParams(p, false, slider).ok());
        QCOMPARE(doc.undoStack()->count(), 2);
        // invalid values are refused
        p.param = 1.5;
        QVERIFY(!doc.setDetectionParams(p, false).ok());
        p.param = 0.5;
        p.cutoffHz = 0;
        QVERIFY(!doc.setDetectionParams(p, false).ok());
        QCOMPARE(doc.undoStack()->count(), 2);
        // sliding back to the start leaves no entry
        const DetectionParams now = doc.detectionParams();
        DetectionParams q = now;
        q.param = 0.1;
        QVERIFY(doc.setDetectionParams(q, false, 9).ok());
        QVERIFY(doc.setDetectionParams(now, false, 9).ok());
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.detectionParams(), now);
    }

    void macroGuardMakesOneEntry()
    {
        MotionDocument doc(syntheticTake(1000));
        {
            MacroGuard guard(doc.undoStack(), CommandText("two cuts"));
            QVERIFY(doc.insertCut(100).ok());
            QVERIFY(doc.insertCut(200).ok());
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.cutCount(), 0);
    }

    void macroGuardLeavesNoEntryWhenNothingHappened()
    {
        MotionDocument doc(syntheticTake(1000));
        QVERIFY(doc.insertCut(100).ok());
        doc.markSaved();
        {
            MacroGuard guard(doc.undoStack(), CommandText("refused"));
            QVERIFY(!doc.insertCut(100).ok());   // duplicate: refused, pushes nothing
            QVERIFY(!doc.insertCut(0).ok());     // out of range: refused
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->index(), 1);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.undoStack()->undoText(), doc.undoStack()->text(0));
        QVERIFY(!doc.undoStack()->canRedo());
        // Nested: the inner empty macro stays inside the outer one, which is kept.
        {
            MacroGuard outer(doc.undoStack(), CommandText("outer"));
            { MacroGuard inner(doc.undoStack(), CommandText("inner")); }
            QVERIFY(doc.insertCut(300).ok());
        }
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("outer"));
        doc.undoStack()->undo();
        QCOMPARE(frames(doc), std::vector<int>{100});
    }

    /** The undo texts are kept as source and arguments: a language switch translates them again, macros too. */
    /** A value holding a marker (a label typed as "50%2") is shown as typed, not filled by the next value. */
    void undoTextsKeepValuesAsTyped()
    {
        TranslationManager tm;
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        CommandText text(QT_TRANSLATE_NOOP("Commands", "Accept suggested label \u201c%1\u201d for clip %2"));
        text.arg(QStringLiteral("lap %2")).arg(3);
        QCOMPARE(text.toString(), QStringLiteral("Accept suggested label \u201clap %2\u201d for clip 3"));
    }

    void undoTextsFollowTheLanguage()
    {
        TranslationManager tm;
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        QVERIFY(doc.insertCut(400).ok());
        {
            MacroGuard guard(doc.undoStack(), CommandText(QT_TRANSLATE_N_NOOP("Commands", "Accept %n suggested label(s)"), 2));
            QVERIFY(doc.setClipLabel(0, QStringLiteral("Walk")).ok());
            QVERIFY(doc.setClipLabel(1, QStringLiteral("Run")).ok());
        }
        QVERIFY(doc.removeCut(600).ok());
        QUndoStack *stack = doc.undoStack();
        QCOMPARE(stack->count(), 3);
        const QStringList english{QStringLiteral("Insert cut at frame 400"), QStringLiteral("Accept 2 suggested labels"),
                                  QStringLiteral("Remove cut at frame 600")};
        auto texts = [stack] {
            QStringList out;
            for (int i = 0; i < stack->count(); ++i)
                out << stack->text(i);
            return out;
        };
        QCOMPARE(texts(), english);

        QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
        QCOMPARE(texts(), english); // made in English: nothing changes until they are translated again
        retranslateCommands(stack);
        QCOMPARE(texts(), (QStringList{QStringLiteral("在第 400 帧插入分割点"), QStringLiteral("接受 2 个建议的标签"),
                                       QStringLiteral("删除第 600 帧的分割点")}));
        QCOMPARE(stack->undoText(), texts().last());
        // The macro is still one entry of two labels, undone and redone as one.
        stack->undo();
        stack->undo();
        QCOMPARE(doc.clip(0).label, QString());
        QCOMPARE(doc.clip(1).label, QString());
        stack->redo();
        QCOMPARE(doc.clip(1).label, QStringLiteral("Run"));

        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        retranslateCommands(stack);
        QCOMPARE(texts(), english);
    }

    /** A bone map by hand is one undo entry: features, candidates and the saved override follow; undo restores all of it. */
    void setBoneMapIsUndoable()
    {
        TakeData data;
        LoadError error;
        QVERIFY2(loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), data, error, true, {}, DetectionParams{}),
                 qPrintable(error.toString()));
        MotionDocument doc(std::move(data));
        QVERIFY(doc.insertCut(1500).ok());
        const auto featuresBefore = doc.features();
        const std::vector<int> cutsBefore = frames(doc);
        BoneMapNames names = boneMapNames(doc.skeleton(), featuresBefore->boneMap);
        // Swap the arms: the feature changes, so do the candidates; the confirmed cut stays.
        std::swap(names[size_t(FeatureBone::LeftUpperArm)], names[size_t(FeatureBone::RightUpperArm)]);
        std::swap(names[size_t(FeatureBone::LeftForearm)], names[size_t(FeatureBone::RightForearm)]);
        names[size_t(FeatureBone::Central)].second = QStringLiteral("Neck1"); // Neck sits on Spine1
        const int entries = doc.undoStack()->count();
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.setBoneMap(names); }).ok);
        QCOMPARE(doc.undoStack()->count(), entries + 1);
        QVERIFY(doc.boneMapOverride() && *doc.boneMapOverride() == names);
        QVERIFY(doc.features() != featuresBefore);
        QVERIFY(doc.features()->q != featuresBefore->q);
        QVERIFY(doc.cutList().indexOf(1500) >= 0 && doc.cutList().cut(doc.cutList().indexOf(1500)).isConfirmed());
        QVERIFY(frames(doc) != cutsBefore);
        doc.undoStack()->undo();
        QVERIFY(!doc.boneMapOverride());
        QVERIFY(doc.features() == featuresBefore);
        QCOMPARE(frames(doc), cutsBefore);
        doc.undoStack()->redo();
        QVERIFY(doc.boneMapOverride() && *doc.boneMapOverride() == names);
        // Refused edits push nothing and say why.
        QVERIFY(!doc.setBoneMap(names).ok());
        names[size_t(FeatureBone::LeftShin)].second = QStringLiteral("NoSuchJoint");
        const EditResult bad = doc.setBoneMap(names);
        QVERIFY(!bad.ok());
        QVERIFY2(bad.reason.contains(QStringLiteral("NoSuchJoint")), qPrintable(bad.reason));
        QCOMPARE(doc.undoStack()->count(), entries + 1);
    }

    /** A new bone map proposes as re-detection does: a candidate the user removed stays away, none lands beside a confirmed cut. */
    void setBoneMapKeepsRejectedCandidatesAway()
    {
        TakeData data;
        LoadError error;
        QVERIFY2(loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), data, error, true, {}, DetectionParams{}),
                 qPrintable(error.toString()));
        MotionDocument doc(std::move(data));
        QVERIFY(doc.cutCount() >= 2);
        const int rejected = doc.cut(0).frame;
        QVERIFY(!doc.cut(0).isConfirmed());
        QVERIFY(doc.removeCut(rejected).ok());
        QCOMPARE(doc.rejectedFrames(), std::vector<int>{rejected});
        const int confirmedNear = doc.cut(0).frame + 5; // a confirmed cut 5 frames from a candidate
        QVERIFY(doc.insertCut(confirmedNear).ok());
        // The same bones, named by hand: the same features and candidates as before.
        const BoneMapNames names = boneMapNames(doc.skeleton(), doc.features()->boneMap);
        QVERIFY(doc.setBoneMap(names).ok());
        QVERIFY2(doc.cutList().indexOf(rejected) < 0, "the rejected candidate came back");
        QCOMPARE(doc.cutList().indexOf(confirmedNear - 5), -1);
        QVERIFY(doc.cutList().cut(doc.cutList().indexOf(confirmedNear)).isConfirmed());
    }

    void modifiedFollowsCleanState()
    {
        MotionDocument doc(syntheticTake(1000));
        QSignalSpy spy(&doc, &MotionDocument::modifiedChanged);
        QVERIFY(!doc.isModified());
        QVERIFY(doc.insertCut(100).ok());
        QVERIFY(doc.isModified());
        doc.markSaved();
        QVERIFY(!doc.isModified());
        doc.undoStack()->undo();
        QVERIFY(doc.isModified());
        doc.undoStack()->redo();
        QVERIFY(!doc.isModified());
        QCOMPARE(spy.count(), 4);
        doc.setName(QStringLiteral("renamed"));
        QVERIFY(doc.isModified());
    }
};

QTEST_GUILESS_MAIN(TestCommands)
#include "tst_commands.moc"
