// A clip's loop range (Make Loop): the undoable edit (redo -> undo -> redo, refusals,
// signals), what happens when cuts move, the project file (saved, read back, version 3
// files migrate without loops, a broken loop is refused with its position), and export
// (BVH and glTF write the loop's frames, optionally seam-blended, and the manifest says so).
#include "document/project.h"
#include "document/projectio.h"
#include "documenttesthelpers.h"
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
using mocapcut::testing::syntheticTake;

class TestClipLoop : public QObject {
    Q_OBJECT
private slots:
    void setUndoRedo()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        QSignalSpy loops(&doc, &MotionDocument::clipLoopChanged);
        QVERIFY(doc.setClipLoop(1, {350, 600}).ok());
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
        QVERIFY(doc.clip(1).hasLoop());
        QCOMPARE(loops.count(), 1);
        QCOMPARE(loops.at(0).at(0).toInt(), 1);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Loop clip 2 over frames 350-600"));
        doc.undoStack()->undo();
        QVERIFY(!doc.clip(1).loop.isSet());
        doc.undoStack()->redo();
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
        QCOMPARE(loops.count(), 3);
        // Clearing is an edit too.
        QVERIFY(doc.setClipLoop(1, {}).ok());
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

    void cutsMovingIntoTheLoop()
    {
        MotionDocument doc(syntheticTake(1000, {300, 700}));
        QVERIFY(doc.setClipLoop(1, {350, 600}).ok());
        // Dragging the clip's end into the loop: the range is kept, export ignores it.
        QVERIFY(doc.moveCut(700, 500).ok());
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
        QVERIFY(!doc.clip(1).hasLoop());
        doc.undoStack()->undo();
        QVERIFY(doc.clip(1).hasLoop());
        // Removing the cut before it merges the clip into the left one, which keeps its own (no) loop.
        QSignalSpy loops(&doc, &MotionDocument::clipLoopChanged);
        QVERIFY(doc.removeCut(300).ok());
        QVERIFY(!doc.clip(0).loop.isSet());
        doc.undoStack()->undo();
        QCOMPARE(doc.clip(1).loop, (LoopRange{350, 600}));
    }

    void savedAndReadBack()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("loops.mocapcut"));
        Project project;
        project.addTake(syntheticTake(1000, {300, 700}));
        QVERIFY(project.take(0)->setClipLoop(1, {350, 600}).ok());
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), 5); // loops came with version 5
        const QJsonArray clips = root.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.at(1).toObject().value(QStringLiteral("loop")).toObject(),
                 (QJsonObject{{QStringLiteral("first"), 350}, {QStringLiteral("last"), 600}}));
        QVERIFY(clips.at(0).toObject().value(QStringLiteral("loop")).isNull());
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(path, data, error), qPrintable(error.toString()));
        QCOMPARE(data.takes.at(0).cuts.clip(1).loop, (LoopRange{350, 600}));
        QCOMPARE(data.takes.at(0).cuts, project.take(0)->cutList());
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
        QFile f(tmp.filePath(QStringLiteral("v3.mocapcut")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(v3).toJson());
        f.close();
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(f.fileName(), data, error), qPrintable(error.toString()));
        QCOMPARE(data.formatVersion, 3);
        QCOMPARE(data.takes.at(0).cuts.clip(1).label, QStringLiteral("jog"));
        QVERIFY(data.takes.at(0).cuts.clip(1).excluded);
        QVERIFY(!data.takes.at(0).cuts.clip(1).loop.isSet());
        QCOMPARE(data.takes.at(0).cuts.rejectedFrames(), std::vector<int>{120});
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
        cuts.setClipLoop(1, {100, 200});  // outside clip 2 (a cut moved): ignored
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
            return;  // glTF files are read back through Assimp in tst_gltfwriter; the frames are the same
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
                                       << "takes[0].clips[1].loop: frames 400-1000 are not a loop inside the take (frames 0-999)";
        QTest::newRow("backwards") << QJsonValue(QJsonObject{{"first", 600}, {"last", 400}}) << "frames 600-400 are not a loop";
        QTest::newRow("no last") << QJsonValue(QJsonObject{{"first", 400}}) << "takes[0].clips[1].loop.last";
        QTest::newRow("not an object") << QJsonValue(12) << "takes[0].clips[1].loop";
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
        QFile f(tmp.filePath(QStringLiteral("bad.mocapcut")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(root).toJson());
        f.close();
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(f.fileName(), data, error));
        QVERIFY2(error.message.contains(message), qPrintable(error.toString()));
    }
};

QTEST_GUILESS_MAIN(TestClipLoop)
#include "tst_cliploop.moc"
