// A clip's loop range (Make Loop): the undoable edit (redo -> undo -> redo, refusals,
// signals), what happens when cuts move, the project file (saved, read back, version 3
// files migrate without loops, a broken loop is refused with its position).
#include "document/project.h"
#include "document/projectio.h"
#include "documenttesthelpers.h"
#include "io/projectformat.h"
#include "io/projectreader.h"

#include <QFile>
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
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), 4);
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
                         {"rejected", QJsonArray()}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 4}, {"generator", "MocapCut 0.1.0"},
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
