// SPDX-License-Identifier: GPL-3.0-or-later
// A clip's loop range (Make Loop): the undoable edit (redo -> undo -> redo, refusals,
// signals), what cut edits do to it (cleared in the same entry when it no longer fits, kept
// with the clip holding it, undo exact, the notice naming the clip), the project file (saved, read back, version 3
// files migrate without loops, a broken loop is refused with its position), and export
// (BVH and glTF write the loop's frames, optionally seam-blended, and the manifest says so).
#include "document/project.h"
#include "project/projectio.h"
#include "documenttesthelpers.h"
#include "undoroundtrip.h"
#include "io/clipexporter.h"
#include "io/projectformat.h"
#include "io/projectreader.h"
#include "io/seamblend.h"
#include "io/takereader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace mocapcut;
using mocapcut::testing::ProjectFileFixture;
using mocapcut::testing::syntheticTake;

class TestClipLoop : public QObject {
    Q_OBJECT
private slots:
    void setUndoRedo()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        QSignalSpy loops(&doc, &MotionDocument::clipLoopChanged);
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.setClipLoop(1, {350, 600}); }).ok);
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
        QVERIFY(doc.clip(1).hasLoop());
        QCOMPARE(loops.count(), 3);  // set, undone, redone
        for (const QList<QVariant> &args : loops)
            QCOMPARE(args.at(0).toInt(), 1);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Loop clip 2 over frames 350-600"));
        // Clearing is an edit too.
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.setClipLoop(1, {}); }).ok);
        QVERIFY(!doc.clip(1).loop.isSet());
        QCOMPARE(doc.undoStack()->text(1), QStringLiteral("Clear the loop of clip 2"));
        doc.undoStack()->undo();
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
    }

    void refusals()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        EditResult r = doc.setClipLoop(1, {200, 600});  // starts in clip 1
        QVERIFY(!r.ok());
        QVERIFY2(r.reason.contains(QStringLiteral("not inside clip 2 (frames 300-699)")), qPrintable(r.reason));
        QVERIFY(!doc.setClipLoop(1, {400, 400}).ok());
        QVERIFY(!doc.setClipLoop(5, {400, 500}).ok());
        QVERIFY(!doc.setClipLoop(1, {}).ok());  // has none
        QVERIFY(doc.setClipLoop(1, {400, 500}).ok());
        QVERIFY(!doc.setClipLoop(1, {400, 500}).ok());  // already
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void movingACutIntoTheLoopClearsItInTheSameEntry()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        const LoopRange loop{350, 600, 2};
        QVERIFY(doc.setClipLoop(1, loop).ok());
        const CutList before = doc.cutList();
        const int entries = doc.undoStack()->count();
        QSignalSpy loops(&doc, &MotionDocument::clipLoopChanged);
        // Dragging the clip's end into the loop: the loop goes, in the move's own entry.
        const EditResult r = doc.moveCut(700, 500);
        QVERIFY(r.ok());
        QVERIFY2(r.notice.contains(QStringLiteral("The loop of clip 2 (frames 350\u2013600) no longer fits")), qPrintable(r.notice));
        QCOMPARE(r.message(), r.notice);
        QVERIFY(!doc.clip(1).loop.isSet());
        QCOMPARE(doc.undoStack()->count(), entries + 1);
        QCOMPARE(loops.count(), 1);
        QCOMPARE(loops.at(0).at(0).toInt(), 1);
        const CutList after = doc.cutList();
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);  // the cut and the loop, cycles included
        QCOMPARE(doc.clip(1).loop, loop);
        doc.undoStack()->redo();
        QCOMPARE(doc.cutList(), after);
        doc.undoStack()->undo();
        // A move that leaves the loop inside its clip keeps it and says nothing.
        const EditResult keep = doc.moveCut(700, 650);
        QVERIFY(keep.ok());
        QVERIFY(keep.notice.isEmpty());
        QCOMPARE(doc.clip(1).loop, loop);
        // The start of the clip moved into the loop from the left.
        QVERIFY(doc.moveCut(300, 400).ok());
        QVERIFY(!doc.clip(1).loop.isSet());
    }

    void aDragJudgesTheLoopWhereItEnds()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        const LoopRange loop{350, 600, 1};
        QVERIFY(doc.setClipLoop(1, loop).ok());
        const CutList before = doc.cutList();
        const int entries = doc.undoStack()->count();
        const int drag = doc.newDragId();
        EditResult r = doc.moveCut(700, 550, drag);
        QVERIFY(r.notice.contains(QStringLiteral("was cleared")));
        QVERIFY(!doc.clip(1).loop.isSet());
        // Out of the loop again in the same drag: the loop is back.
        r = doc.moveCut(550, 650, drag);
        QVERIFY2(r.notice.contains(QStringLiteral("The loop of clip 2 (frames 350\u2013600) fits inside the clip again")), qPrintable(r.notice));
        QCOMPARE(doc.clip(1).loop, loop);
        r = doc.moveCut(650, 580, drag);
        QVERIFY(!doc.clip(1).loop.isSet());
        doc.finishDrag(drag);
        QCOMPARE(doc.undoStack()->count(), entries + 1);  // one entry for the whole drag
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);
        // A drag into the loop and back to where it began leaves no entry and the loop as it was.
        const int back = doc.newDragId();
        QVERIFY(doc.moveCut(700, 500, back).ok());
        QVERIFY(doc.moveCut(500, 700, back).ok());
        doc.finishDrag(back);
        QCOMPARE(doc.undoStack()->index(), entries);
        QCOMPARE(doc.cutList(), before);
        // Escape during a drag into the loop puts both back.
        const int cancelled = doc.newDragId();
        QVERIFY(doc.moveCut(700, 400, cancelled).ok());
        doc.cancelDrag(cancelled);
        QCOMPARE(doc.undoStack()->index(), entries);
        QCOMPARE(doc.cutList(), before);
    }

    void aCutInsertedKeepsTheLoopWithItsHalf()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        const LoopRange loop{350, 600, 2};
        QVERIFY(doc.setClipLoop(1, loop).ok());
        const CutList before = doc.cutList();
        // Before the loop: the right half holds it, the left half has none.
        EditResult r = doc.insertCut(320);
        QVERIFY(r.ok());
        QVERIFY(r.notice.isEmpty());
        QVERIFY(!doc.clip(1).loop.isSet());
        QCOMPARE(doc.clip(2).loop, loop);
        QVERIFY(doc.clip(2).hasLoop());
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);
        // After it: the left half keeps it.
        QVERIFY(doc.splitClip(650).ok());
        QCOMPARE(doc.clip(1).loop, loop);
        QVERIFY(!doc.clip(2).loop.isSet());
        doc.undoStack()->undo();
        // Inside it: neither half keeps it, and undo gives the clip its loop back.
        r = doc.insertCut(400);
        QVERIFY2(r.notice.contains(QStringLiteral("clip 2 (frames 350\u2013600)")), qPrintable(r.notice));
        QVERIFY(!doc.clip(1).loop.isSet());
        QVERIFY(!doc.clip(2).loop.isSet());
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);
        doc.undoStack()->redo();
        QVERIFY(!doc.clip(1).loop.isSet());
    }

    void removingACutMergesTheLoops()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        QVERIFY(doc.setClipLoop(1, {350, 600, 1}).ok());
        const CutList before = doc.cutList();
        // The merged clip holds the right clip's loop when the left one has none.
        EditResult r = doc.removeCut(300);
        QVERIFY(r.ok());
        QVERIFY(r.notice.isEmpty());
        QCOMPARE(doc.clip(0).loop, (LoopRange{350, 600, 1}));
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), before);
        // Two loops cannot both stay: the left clip's wins, the notice names the other.
        QVERIFY(doc.setClipLoop(0, {50, 250, 3}).ok());
        const CutList two = doc.cutList();
        r = doc.removeCut(300);
        QVERIFY2(r.notice.contains(QStringLiteral("clip 2 (frames 350\u2013600)")), qPrintable(r.notice));
        QCOMPARE(doc.clip(0).loop, (LoopRange{50, 250, 3}));
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), two);
        // Removing every cut in a range: one entry, one notice for the loops it dropped.
        QVERIFY(doc.setClipLoop(2, {750, 900, 1}).ok());
        const CutList three = doc.cutList();
        r = doc.removeCutsInRange(0, 999);
        QVERIFY2(r.notice.startsWith(QStringLiteral("2 loop range")) && r.notice.contains(QStringLiteral("no longer fit")), qPrintable(r.notice));
        QCOMPARE(doc.clip(0).loop, (LoopRange{50, 250, 3}));
        doc.undoStack()->undo();
        QCOMPARE(doc.cutList(), three);
    }

    void detectionKeepsLoopsWithTheirFrames()
    {
        // Re-detection replaces the candidates: a loop goes to the new clip that holds it.
        CutList cuts = CutList::fromCuts(1000, {Cut{300, CutState::Candidate, {}}, Cut{700, CutState::Candidate, {}}});
        cuts.setClipLoop(1, {350, 600, 2});
        CandidateList moved;
        for (int f : {320, 800}) {
            Candidate c;
            c.frame = f;
            moved.push_back(c);
        }
        const CutList kept = cuts.withCandidates(moved);
        QCOMPARE(kept.clipCount(), 3);
        QCOMPARE(kept.clip(1).loop, (LoopRange{350, 600, 2}));
        QVERIFY(kept.isValid());
        CandidateList inside;
        Candidate c;
        c.frame = 500;
        inside.push_back(c);
        const CutList dropped = cuts.withCandidates(inside);
        for (const Clip &clip : dropped.clips())
            QVERIFY(!clip.loop.isSet());
        // A loop outside its clip (a file edited by hand) is dropped when the list is built.
        const CutList loaded = CutList::fromCuts(1000, {Cut{300, CutState::Confirmed, {}}},
                                                 {ClipAttributes{QString(), false, {100, 400, 1}}, ClipAttributes{QString(), false, {400, 900, 1}}});
        QVERIFY(!loaded.clip(0).loop.isSet());
        QCOMPARE(loaded.clip(1).loop, (LoopRange{400, 900, 1}));
        QVERIFY(loaded.isValid());
        CutList broken = loaded;
        broken.setClipLoop(0, {100, 400});
        QString why;
        QVERIFY(!broken.isValid(&why));
        QVERIFY2(why.contains(QStringLiteral("loop 100-400 of clip 0")), qPrintable(why));
    }

    void savedAndReadBack()
    {
        ProjectFileFixture file(QStringLiteral("loops.mocapcut"), syntheticTake(1000, {300, 700}));
        QVERIFY(file.doc->setClipLoop(1, {350, 600, 2}).ok());
        QString why;
        QVERIFY2(saveProject(file.project, file.path, &why), qPrintable(why));
        QFile f(file.path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(root.value(QStringLiteral("formatVersion")).toInt() >= 5); // loops came with version 5
        const QJsonArray clips = root.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.at(1).toObject().value(QStringLiteral("loop")).toObject(),
                 (QJsonObject{{QStringLiteral("first"), 350}, {QStringLiteral("last"), 600}, {QStringLiteral("cycles"), 2}}));
        QVERIFY(clips.at(0).toObject().value(QStringLiteral("loop")).isNull());
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file.path, data, error), qPrintable(error.toString()));
        QCOMPARE(data.takes.at(0).cuts.clip(1).loop, (LoopRange{350, 600, 2}));
        QCOMPARE(data.takes.at(0).cuts, file.doc->cutList());
    }

    void version3FilesOpenWithoutLoops()
    {
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray{QJsonObject{{"frame", 300}, {"state", "confirmed"}}}},
                         {"clips", QJsonArray{QJsonObject{{"label", "walk"}, {"excluded", false}},
                                              QJsonObject{{"label", "jog"}, {"excluded", true}}}},
                         {"rejected", QJsonArray{120}}};
        QJsonObject v3{{"format", "mocapcut-project"}, {"formatVersion", 3}, {"generator", "MocapCut 0.1.0"},
                       {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QJsonObject migrated = v3;
        QString why;
        QVERIFY2(ProjectFormat::migrate(migrated, 3, &why), qPrintable(why));
        QCOMPARE(migrated.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        const QJsonArray clips = migrated.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("clips")).toArray();
        QVERIFY(clips.at(0).toObject().contains(QStringLiteral("loop")));
        QVERIFY(clips.at(1).toObject().value(QStringLiteral("loop")).isNull());

        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("v3.mocapcut"));
        QVERIFY(testing::writeJsonFile(file, v3));
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file, data, error), qPrintable(error.toString()));
        QCOMPARE(data.formatVersion, 3);
        QCOMPARE(data.takes.at(0).cuts.clip(1).label, QStringLiteral("jog"));
        QVERIFY(data.takes.at(0).cuts.clip(1).excluded);
        QVERIFY(!data.takes.at(0).cuts.clip(1).loop.isSet());
        QCOMPARE(data.takes.at(0).cuts.rejectedFrames(), std::vector<int>{120});
    }

    void loopOutsideItsClipIsDroppedWithANote()
    {
        // A file written by hand or by an older build: clip 1's loop runs past its end (cut at 300).
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray{QJsonObject{{"frame", 300}, {"state", "confirmed"}}}},
                         {"clips", QJsonArray{QJsonObject{{"label", "walk"}, {"excluded", false},
                                                          {"loop", QJsonObject{{"first", 100}, {"last", 400}}}},
                                              QJsonObject{{"label", "jog"}, {"excluded", false},
                                                          {"loop", QJsonObject{{"first", 400}, {"last", 900}}}}}},
                         {"rejected", QJsonArray()}, {"suggestions", QJsonArray()}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 5}, {"generator", "MocapCut 0.1.0"},
                         {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("outside.mocapcut"));
        QVERIFY(testing::writeJsonFile(file, root));
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file, data, error), qPrintable(error.toString()));
        QVERIFY(!data.takes.at(0).cuts.clip(0).loop.isSet());
        QCOMPARE(data.takes.at(0).cuts.clip(1).loop, (LoopRange{400, 900, 0}));
        QCOMPARE(data.notes.size(), 1);
        QCOMPARE(data.notes.front(), QStringLiteral("t: the loop 100\u2013400 of clip 1 lies outside the clip (frames 0\u2013299) and was dropped."));
        // Opening the project says so with the other load warnings (the source is missing too).
        LoadedProject loaded;
        QVERIFY2(loadProject(file, loaded, error), qPrintable(error.toString()));
        QVERIFY2(loaded.warnings.contains(data.notes.front()), qPrintable(loaded.warnings.join(QLatin1Char('|'))));
    }

    void exportWritesTheLoop_data()
    {
        QTest::addColumn<int>("format");
        QTest::addColumn<bool>("oneFile");
        QTest::addColumn<int>("blend");
        QTest::newRow("bvh") << int(ExportFormat::Bvh) << false << 0;
        QTest::newRow("bvh, seam blend") << int(ExportFormat::Bvh) << false << 12;
        QTest::newRow("glb, seam blend") << int(ExportFormat::Glb) << false << 12;
        QTest::newRow("glb one file, seam blend") << int(ExportFormat::Glb) << true << 12;
        QTest::newRow("fbx, seam blend") << int(ExportFormat::Fbx) << false << 12;
        QTest::newRow("fbx one file, seam blend") << int(ExportFormat::Fbx) << true << 12;
    }

    void exportWritesTheLoop()
    {
        QFETCH(int, format);
        QFETCH(bool, oneFile);
        QFETCH(int, blend);
        Take take;
        LoadError error;
        QVERIFY2(readTake(mocapcut::testing::dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), take, error), qPrintable(error.toString()));
        // The jumping jacks (frames 0-468) loop over 272-404; the twists after them do not.
        CutList cuts(take.motion.frameCount());
        Cut cut;
        cut.frame = 469;
        cuts.insert(cut);
        cut.frame = 1213;
        cuts.insert(cut);
        cuts.setClipLoop(0, {272, 404});
        cuts.setClipLoop(1, {100, 200});  // outside clip 2 (set past the document's checks): ignored
        QTemporaryDir out;
        ExportOptions options;
        options.format = ExportFormat(format);
        options.oneFilePerTake = oneFile;
        options.seamBlendFrames = blend;
        const ExportResult r = ClipExporter::exportTake(take, QStringLiteral("13_29"), cuts, out.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 3);
        QCOMPARE(r.clips[0].start, 272);
        QCOMPARE(r.clips[0].end, 404);
        QCOMPARE(r.clips[0].frames, 133);
        QVERIFY(r.clips[0].loop);
        QCOMPARE(r.clips[0].seamBlendFrames, blend);
        QCOMPARE(r.clips[1].start, 469);
        QVERIFY(!r.clips[1].loop);
        QFile manifest(r.manifestJson);
        QVERIFY(manifest.open(QIODevice::ReadOnly));
        const QJsonObject m = QJsonDocument::fromJson(manifest.readAll()).object();
        const QJsonArray list = m.value(QStringLiteral("clips")).toArray();
        QVERIFY(list.at(0).toObject().value(QStringLiteral("loop")).toBool());
        QCOMPARE(list.at(0).toObject().value(QStringLiteral("seamBlendFrames")).toInt(), blend);
        QVERIFY(!list.at(1).toObject().value(QStringLiteral("loop")).toBool());
        QCOMPARE(list.at(1).toObject().value(QStringLiteral("seamBlendFrames")).toInt(), 0);
        // The manifest is merged with later exports: the loop fields survive being read back.
        QList<ExportedClip> back;
        QVERIFY(ClipExporter::readManifest(out.path(), back));
        QVERIFY(back.at(0).loop);
        QCOMPARE(back.at(0).seamBlendFrames, blend);

        QVERIFY(QFileInfo::exists(QDir(out.path()).filePath(r.clips[0].file)));
        if (options.format != ExportFormat::Bvh)
            return;  // glTF and FBX files are read back through Assimp in tst_gltfwriter and tst_fbxwriter
        // Read the loop back: the loop's frames, the last ones blended when asked.
        Take written;
        QVERIFY2(readTake(QDir(out.path()).filePath(r.clips[0].file), written, error), qPrintable(error.toString()));
        QCOMPARE(written.motion.frameCount(), 133);
        const Motion expected = loopWithSeamBlend(take, 272, 404, blend);
        for (int f : {0, 60, 120, 132})
            for (int c = 0; c < expected.channelCount(); ++c)
                QVERIFY(std::abs(written.motion.value(f, c) - expected.value(f, c)) < 1e-3f);
        bool lastBlended = false;
        for (int c = 0; c < expected.channelCount(); ++c)
            lastBlended = lastBlended || std::abs(written.motion.value(132, c) - take.motion.value(404, c)) > 1e-3f;
        QCOMPARE(lastBlended, blend > 0);
    }

    void brokenLoopIsRefused_data()
    {
        QTest::addColumn<QJsonValue>("loop");
        QTest::addColumn<QString>("message");
        QTest::newRow("past the take") << QJsonValue(QJsonObject{{"first", 400}, {"last", 1000}})
                                       << "t.bvh: clip 2 loop: frames 400-1000 are not a loop inside the take (frames 0-999) (takes[0].clips[1].loop)";
        QTest::newRow("backwards") << QJsonValue(QJsonObject{{"first", 600}, {"last", 400}}) << "frames 600-400 are not a loop";
        QTest::newRow("no last") << QJsonValue(QJsonObject{{"first", 400}}) << "t.bvh: clip 2 loop last: expected a whole number, found nothing (takes[0].clips[1].loop.last)";
        QTest::newRow("not an object") << QJsonValue(12) << "t.bvh: clip 2 loop: expected an object, found 12 (takes[0].clips[1].loop)";
        QTest::newRow("negative cycles") << QJsonValue(QJsonObject{{"first", 400}, {"last", 600}, {"cycles", -2}})
                                         << "t.bvh: clip 2 loop cycles: -2 is not a number of cycles (takes[0].clips[1].loop.cycles)";
        QTest::newRow("cycles not a number") << QJsonValue(QJsonObject{{"first", 400}, {"last", 600}, {"cycles", "two"}})
                                             << "t.bvh: clip 2 loop cycles: expected a whole number, found \"two\" (takes[0].clips[1].loop.cycles)";
    }

    void brokenLoopIsRefused()
    {
        QFETCH(QJsonValue, loop);
        QFETCH(QString, message);
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray{QJsonObject{{"frame", 300}, {"state", "confirmed"}}}},
                         {"clips", QJsonArray{QJsonObject{{"label", ""}, {"excluded", false}, {"loop", QJsonValue::Null}},
                                              QJsonObject{{"label", ""}, {"excluded", false}, {"loop", loop}}}},
                         {"rejected", QJsonArray()},
                         {"suggestions", QJsonArray()}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 5}, {"generator", "MocapCut 0.1.0"},
                         {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("bad.mocapcut"));
        QVERIFY(testing::writeJsonFile(file, root));
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(file, data, error));
        QVERIFY2(error.message.contains(message), qPrintable(error.toString()));
    }
};

QTEST_GUILESS_MAIN(TestClipLoop)
#include "tst_cliploop.moc"
