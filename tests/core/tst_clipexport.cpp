// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/clippicker.h"
#include "document/project.h"
#include "project/libraryclips.h"
#include "project/projectexport.h"
#include "documenttesthelpers.h"
#include "io/clipexporter.h"
#include "io/takereader.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace mocapcut;
using namespace mocapcut::testing;

class TestClipExport : public QObject {
    Q_OBJECT
private:
    TakeData mTake;

private slots:
    void initTestCase()
    {
        LoadError error;
        QVERIFY2(loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), mTake, error, false), qPrintable(error.toString()));
    }

    void fileNames_data()
    {
        QTest::addColumn<QString>("tmpl");
        QTest::addColumn<QString>("take");
        QTest::addColumn<int>("index");
        QTest::addColumn<QString>("label");
        QTest::addColumn<QString>("expected");
        QTest::newRow("default") << "{take}_{index:02}_{label}" << "13_29" << 3 << "walk" << "13_29_03_walk.bvh";
        QTest::newRow("no label") << "{take}_{index:02}_{label}" << "13_29" << 3 << "" << "13_29_03.bvh";
        QTest::newRow("unsafe") << "{take}_{index:02}_{label}" << "a/b" << 12 << "jump: left?*" << "a_b_12_jump_left.bvh";
        QTest::newRow("spaces and quotes") << "{label}" << "t" << 1 << "wipe \"window\"" << "wipe_window.bvh";
        QTest::newRow("chinese kept") << "{take}-{label}" << "t" << 1 << "\u8d70\u8def" << "t-\u8d70\u8def.bvh";
        QTest::newRow("ranges") << "{take}_{start}-{end}_{frames}" << "t" << 1 << "" << "t_100-199_100.bvh";
        QTest::newRow("wide index") << "{index:4}" << "t" << 7 << "" << "0007.bvh";
        QTest::newRow("dots") << "../{label}" << "t" << 2 << ".." << "clip_02.bvh";
        QTest::newRow("literal unsafe") << "x<y>|{index}" << "t" << 2 << "" << "x_y_2.bvh";
    }
    void fileNames()
    {
        QFETCH(QString, tmpl);
        QFETCH(QString, take);
        QFETCH(int, index);
        QFETCH(QString, label);
        QFETCH(QString, expected);
        QCOMPARE(ClipExporter::fileName(tmpl, take, index, label, 100, 199), expected);
    }

    /** export -> readTake -> every row equals the source slice, and the manifest says so. */
    void exportReimportsIdentically()
    {
        MotionDocument doc(mTake);
        for (int f : {400, 1300, 2200, 3500})
            QVERIFY(doc.insertCut(f).ok());
        QVERIFY(doc.setClipLabel(0, QStringLiteral("stand")).ok());
        QVERIFY(doc.setClipLabel(1, QStringLiteral("jumping, jacks")).ok());
        QVERIFY(doc.setClipLabel(2, QStringLiteral("stand")).ok());  // same label twice: distinct names
        QVERIFY(doc.setClipExcluded(3, true).ok());
        QTemporaryDir tmp;
        const ExportResult r = exportDocument(doc, tmp.path());
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 4);  // 5 clips, one excluded
        QCOMPARE(r.clips[0].file, QStringLiteral("13_29_01_stand.bvh"));
        QCOMPARE(r.clips[1].file, QStringLiteral("13_29_02_jumping_jacks.bvh"));
        QCOMPARE(r.clips[2].file, QStringLiteral("13_29_03_stand.bvh"));
        QCOMPARE(r.clips[3].file, QStringLiteral("13_29_05.bvh"));
        QCOMPARE(r.clips[3].clipIndex, 5);
        const Motion &src = doc.motion();
        for (const ExportedClip &c : r.clips) {
            Take back;
            LoadError error;
            QVERIFY2(readTake(tmp.filePath(c.file), back, error), qPrintable(error.toString()));
            QCOMPARE(back.skeleton, doc.skeleton());
            QCOMPARE(back.motion.frameCount(), c.frames);
            QCOMPARE(back.motion.frameTime(), src.frameTime());
            QCOMPARE(back.motion, src.slice(c.start, c.end));
            QVERIFY(back.warnings.isEmpty());
        }
        QCOMPARE(r.clips[1].start, 400);
        QCOMPARE(r.clips[1].end, 1299);
        QCOMPARE(r.clips[1].frames, 900);
        QCOMPARE(r.clips[1].seconds, 900 * src.frameTime());

        // manifests
        QFile json(r.manifestJson);
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonArray clips = QJsonDocument::fromJson(json.readAll()).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.size(), 4);
        const QJsonObject c1 = clips[1].toObject();
        QCOMPARE(c1.value(QStringLiteral("take")).toString(), QStringLiteral("13_29"));
        QCOMPARE(c1.value(QStringLiteral("clipIndex")).toInt(), 2);
        QCOMPARE(c1.value(QStringLiteral("label")).toString(), QStringLiteral("jumping, jacks"));
        QCOMPARE(c1.value(QStringLiteral("start")).toInt(), 400);
        QCOMPARE(c1.value(QStringLiteral("end")).toInt(), 1299);
        QCOMPARE(c1.value(QStringLiteral("frames")).toInt(), 900);
        QCOMPARE(c1.value(QStringLiteral("file")).toString(), QStringLiteral("13_29_02_jumping_jacks.bvh"));
        QFile csv(r.manifestCsv);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 5);
        QCOMPARE(lines[0], QStringLiteral("take,clipIndex,label,start,end,frames,seconds,file"));
        QCOMPARE(lines[2], QStringLiteral("13_29,2,\"jumping, jacks\",400,1299,900,%1,13_29_02_jumping_jacks.bvh")
                               .arg(QString::number(900 * src.frameTime(), 'f', 6)));

        // includeExcluded writes all five
        QTemporaryDir tmp2;
        ExportOptions all;
        all.includeExcluded = true;
        all.nameTemplate = QStringLiteral("{index:03}");
        const ExportResult r2 = exportDocument(doc, tmp2.path(), all);
        QVERIFY(r2.ok());
        QCOMPARE(r2.clips.size(), 5);
        QVERIFY(QFile::exists(tmp2.filePath(QStringLiteral("004.bvh"))));
    }

    void missingSourceRefused()
    {
        MotionDocument doc(syntheticTake(100, {50}));
        TakeData d = doc.data();
        d.source.state = SourceState::Missing;
        d.source.stateMessage = QStringLiteral("gone");
        doc.adopt(d);
        QTemporaryDir tmp;
        const ExportResult r = exportDocument(doc, tmp.path());
        QVERIFY(!r.ok());
        QVERIFY(r.error.contains(QStringLiteral("missing")));
        QVERIFY(QDir(tmp.path()).isEmpty());
    }

    /** A project's export leaves out a take whose source is missing and names it; with every take missing it writes nothing. */
    void projectExportSkipsAMissingSource()
    {
        Project project;
        project.addTake(mTake);
        TakeData gone = syntheticTake(100, {50});
        gone.name = QStringLiteral("gone");
        gone.source.absolutePath = QStringLiteral("/takes/gone.bvh");
        gone.source.state = SourceState::Missing;
        project.addTake(std::move(gone));
        QVERIFY(project.take(0)->insertCut(2000).ok());
        QTemporaryDir tmp;
        const ExportResult r = exportProject(project, tmp.path());
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 2);
        QCOMPARE(r.skipped, QStringList{QStringLiteral("gone (%1)").arg(QDir::toNativeSeparators(QStringLiteral("/takes/gone.bvh")))});
        // The selection of clips by label does the same.
        LibraryClip first, missing;
        first.take = 0;
        first.clip = 0;
        missing.take = 1;
        missing.clip = 0;
        const ExportResult selection = exportLibraryClips(project, {first, missing}, tmp.filePath(QStringLiteral("sel")));
        QVERIFY2(selection.ok(), qPrintable(selection.error));
        QCOMPARE(selection.clips.size(), 1);
        QCOMPARE(selection.skipped.size(), 1);

        project.removeTake(0);
        QTemporaryDir empty;
        const ExportResult none = exportProject(project, empty.path());
        QVERIFY(!none.ok());
        QVERIFY2(none.error.contains(QStringLiteral("nothing was exported")), qPrintable(none.error));
        QVERIFY(QDir(empty.path()).isEmpty());
    }

    void projectExportSharesOneManifest()
    {
        Project project;
        project.addTake(mTake);
        TakeData other;
        LoadError error;
        QVERIFY(loadNewTake(dataPath(QStringLiteral("cmu/bvh/14_14.bvh")), other, error, true));
        const int otherClips = other.cuts.clipCount();
        project.addTake(std::move(other));
        QVERIFY(project.take(0)->insertCut(2000).ok());
        QTemporaryDir tmp;
        const ExportResult r = exportProject(project, tmp.path());
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 2 + otherClips);
        QCOMPARE(r.clips.last().take, QStringLiteral("14_14"));
    }

    /** A second export into the same folder asks before replacing and keeps the other take's manifest entries. */
    void exportIntoUsedFolder()
    {
        MotionDocument a(mTake);
        QVERIFY(a.insertCut(2000).ok());
        MotionDocument b(mTake);
        QVERIFY(b.insertCut(1000).ok());
        b.setName(QStringLiteral("other"));
        QTemporaryDir tmp;
        QVERIFY(exportDocument(a, tmp.path()).ok());
        const ExportResult rb = exportDocument(b, tmp.path());
        QVERIFY2(rb.ok(), qPrintable(rb.error));
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(tmp.path(), manifest));
        QCOMPARE(manifest.size(), 4);  // 13_29's two clips are still listed
        QCOMPARE(manifest.first().take, QStringLiteral("13_29"));
        QCOMPARE(manifest.last().take, QStringLiteral("other"));
        QFile csv(tmp.filePath(QStringLiteral("manifest.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 5);

        // the same take again: refused, nothing touched
        const QDateTime before = QFileInfo(tmp.filePath(QStringLiteral("13_29_01.bvh"))).lastModified();
        QFile::resize(tmp.filePath(QStringLiteral("13_29_02.bvh")), 10);
        const ExportResult again = exportDocument(a, tmp.path());
        QVERIFY(!again.ok());
        QCOMPARE(again.conflicts, QStringList({QStringLiteral("13_29_01.bvh"), QStringLiteral("13_29_02.bvh")}));
        QVERIFY2(again.error.contains(QStringLiteral("13_29_01.bvh")), qPrintable(again.error));
        QCOMPARE(QFileInfo(tmp.filePath(QStringLiteral("13_29_02.bvh"))).size(), 10);
        QCOMPARE(QFileInfo(tmp.filePath(QStringLiteral("13_29_01.bvh"))).lastModified(), before);

        ExportOptions replace;
        replace.overwrite = true;
        const ExportResult forced = exportDocument(a, tmp.path(), replace);
        QVERIFY2(forced.ok(), qPrintable(forced.error));
        QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("13_29_02.bvh"))).size() > 10);
        QVERIFY(ClipExporter::readManifest(tmp.path(), manifest));
        QCOMPARE(manifest.size(), 4);  // replaced entries, not duplicated ones
        QCOMPARE(manifest.first().take, QStringLiteral("other"));

        // a foreign manifest.json is a file the export would replace
        QTemporaryDir foreign;
        QFile m(foreign.filePath(QStringLiteral("manifest.json")));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write("{\"mine\": true}");
        m.close();
        QCOMPARE(exportDocument(b, foreign.path()).conflicts, QStringList{QStringLiteral("manifest.json")});

        // glTF clips beside BVH ones: each entry names its format, the folder's is "mixed"
        ExportOptions glb;
        glb.format = ExportFormat::Glb;
        glb.oneFilePerTake = true;
        const ExportResult rg = exportDocument(b, tmp.path(), glb);
        QVERIFY2(rg.ok(), qPrintable(rg.error));
        QVERIFY(ClipExporter::readManifest(tmp.path(), manifest));
        QCOMPARE(manifest.size(), 6);
        QCOMPARE(manifest.first().format, QStringLiteral("bvh"));
        QCOMPARE(manifest.last().format, QStringLiteral("glb"));
        QCOMPARE(manifest.last().file, QStringLiteral("other.glb"));
        QVERIFY(!manifest.last().animation.isEmpty());
        QFile mixed(rg.manifestJson);
        QVERIFY(mixed.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(mixed.readAll()).object().value(QStringLiteral("format")).toString(), QStringLiteral("mixed"));
        // the same glTF layout again asks first too (its one file per take exists)
        QCOMPARE(exportDocument(b, tmp.path(), glb).conflicts, QStringList{QStringLiteral("other.glb")});
    }

    /**
     * One clip exported on its own keeps its number in the take: clip k is written as "{take}_0k_…"
     * with clipIndex k in both manifests, the name a whole-take export gives it.
     */
    void singleClipKeepsItsNumber()
    {
        MotionDocument doc(mTake);
        for (int f = 300; f < 3000; f += 300)
            QVERIFY(doc.insertCut(f).ok());
        QVERIFY(doc.clipCount() >= 9);
        QVERIFY(doc.setClipLabel(6, QStringLiteral("wave hand")).ok());
        QTemporaryDir tmp;
        const ExportResult r = ClipExporter::exportClip(doc.take(), doc.name(), doc.clip(6), tmp.path());
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 1);
        QCOMPARE(r.clips[0].clipIndex, 7);
        QCOMPARE(r.clips[0].file, QStringLiteral("13_29_07_wave_hand.bvh"));
        QCOMPARE(r.clips[0].start, doc.clip(6).first);
        QCOMPARE(r.clips[0].end, doc.clip(6).last);
        QVERIFY(QFileInfo::exists(tmp.filePath(QStringLiteral("13_29_07_wave_hand.bvh"))));
        QFile json(r.manifestJson);
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonArray clips = QJsonDocument::fromJson(json.readAll()).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.size(), 1);
        QCOMPARE(clips[0].toObject().value(QStringLiteral("clipIndex")).toInt(), 7);
        QFile csv(r.manifestCsv);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(csv.readAll()).contains(QStringLiteral("\n13_29,7,wave hand,")));
        // the same name as the whole take's export gives the clip
        QTemporaryDir whole;
        const ExportResult all = exportDocument(doc, whole.path());
        QVERIFY2(all.ok(), qPrintable(all.error));
        QCOMPARE(all.clips[6].file, r.clips[0].file);

        // Unlabelled clips 8 and then 9 into the same folder: two files, nothing to replace.
        const ExportResult r8 = ClipExporter::exportClip(doc.take(), doc.name(), doc.clip(7), tmp.path());
        QVERIFY2(r8.ok(), qPrintable(r8.error));
        const ExportResult r9 = ClipExporter::exportClip(doc.take(), doc.name(), doc.clip(8), tmp.path());
        QVERIFY2(r9.ok(), qPrintable(r9.error));
        QVERIFY(r9.conflicts.isEmpty());
        QCOMPARE(r8.clips[0].file, QStringLiteral("13_29_08.bvh"));
        QCOMPARE(r9.clips[0].file, QStringLiteral("13_29_09.bvh"));
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(tmp.path(), manifest));
        QCOMPARE(manifest.size(), 3);
        QList<int> indices;
        for (const ExportedClip &c : manifest)
            indices << c.clipIndex;
        std::sort(indices.begin(), indices.end());
        QCOMPARE(indices, (QList<int>{7, 8, 9}));
    }

    /** Pick a frame of an unsegmented take, export just its clip. */
    void pickFrameAndExportItsClip()
    {
        MotionDocument doc(mTake);
        QCOMPARE(doc.cutCount(), 0);
        const ClipPick pick = ClipPicker::pick(doc, {2000});
        QVERIFY2(pick.ok(), qPrintable(pick.reason));
        QVERIFY(pick.fromDetection);
        QVERIFY(pick.first <= 2000 && pick.last >= 2000);
        QVERIFY(pick.frameCount() < doc.frameCount());
        // it agrees with detecting on the whole take
        auto full = doc.runDetection(doc.detectionParams());
        QVERIFY(full);
        int left = 0, right = doc.frameCount();
        for (const Candidate &c : full->candidates) {
            if (c.frame <= 2000)
                left = c.frame;
            else if (right == doc.frameCount())
                right = c.frame;
        }
        qInfo("picked [%d, %d], full detection [%d, %d]", pick.first, pick.last, left, right - 1);
        QVERIFY(std::abs(pick.first - left) <= 12);
        QVERIFY(std::abs(pick.last - (right - 1)) <= 12);

        QTemporaryDir tmp;
        const ExportResult r = ClipExporter::exportRange(doc.take(), doc.name(), pick.first, pick.last, pick.label, tmp.path());
        QVERIFY2(r.ok(), qPrintable(r.error));
        Take back;
        LoadError error;
        QVERIFY(readTake(tmp.filePath(r.clips[0].file), back, error));
        QCOMPARE(back.motion, doc.motion().slice(pick.first, pick.last));
    }
};

QTEST_GUILESS_MAIN(TestClipExport)
#include "tst_clipexport.moc"
