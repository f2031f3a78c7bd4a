// SPDX-License-Identifier: GPL-3.0-or-later
// The steps of a clip export, each alone: planning file names, conflicts, lazy loading,
// writing a take's clips, merging the manifest; and the export-format list they read.
#include "io/clipexportsteps.h"
#include "io/exportformats.h"
#include "io/takereader.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::clipexport;

class TestClipExportSteps : public QObject {
    Q_OBJECT
private:
    Take mTake;
    CutList mCuts;

    std::vector<ExportSource> inMemory() const { return {ExportSource{&mTake, QStringLiteral("13_29"), &mCuts, {}}}; }

private slots:
    void initTestCase()
    {
        LoadError error;
        QVERIFY2(readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s.bvh"), mTake, error), qPrintable(error.toString()));
        mCuts = CutList(mTake.motion.frameCount());
    }

    void exportFormatsList()
    {
        const std::vector<ExportFormatInfo> formats = exportFormats();
        QCOMPARE(formats.size(), size_t(3));
        QCOMPARE(exportFormatIds(), QStringLiteral("bvh, glb (or gltf), fbx"));
        QCOMPARE(formats.front().format, ExportFormat::Bvh); // the default first
        for (const ExportFormatInfo &f : formats) {
            QCOMPARE(exportFormatById(f.id), std::optional<ExportFormat>(f.format));
            QCOMPARE(exportFormatInfo(f.format).id, f.id);
            QVERIFY(f.dialogName.contains(QStringLiteral(".") + f.id));
            QCOMPARE(fileLayout([&] { ExportOptions o; o.format = f.format; return o; }()).suffix, f.id);
        }
        QVERIFY(!exportFormatInfo(ExportFormat::Bvh).severalAnimations);
        QVERIFY(exportFormatInfo(ExportFormat::Glb).severalAnimations);
        QVERIFY(!exportFormatById(QStringLiteral("obj")));
        QCOMPARE(exportFormatById(QStringLiteral("gltf")), std::optional<ExportFormat>(ExportFormat::Glb)); // what the guide calls it
    }

    void planningNumbersCollidingNames()
    {
        const QList<Job> jobs{{0, QStringLiteral("13_29"), 1, QStringLiteral("walk"), 0, 99},
                              {0, QStringLiteral("13_29"), 1, QStringLiteral("walk"), 100, 199},
                              {0, QStringLiteral("13_29"), 1, QStringLiteral("WALK"), 200, 299}};
        ExportOptions options;
        FilePlan plan;
        QCOMPARE(planFiles(inMemory(), jobs, options, fileLayout(options), plan), QString());
        // Names differing only in case collide too (they would on Windows and macOS).
        QCOMPARE(plan.names, QStringList({QStringLiteral("13_29_01_walk.bvh"), QStringLiteral("13_29_01_walk_2.bvh"),
                                          QStringLiteral("13_29_01_WALK_3.bvh")}));
        QCOMPARE(plan.used.size(), 3);

        options.format = ExportFormat::Glb;
        options.oneFilePerTake = true;
        QCOMPARE(planFiles(inMemory(), jobs, options, fileLayout(options), plan), QString());
        QCOMPARE(plan.names, QStringList(3, QStringLiteral("13_29.glb")));
        QCOMPARE(plan.takeFiles.value(0), QStringLiteral("13_29.glb"));
    }

    void planningRefusesFramesOutsideTheTake()
    {
        const int frames = mTake.motion.frameCount();
        const QList<Job> jobs{{0, QStringLiteral("13_29"), 1, QString(), 10, frames}};
        ExportOptions options;
        FilePlan plan;
        const QString error = planFiles(inMemory(), jobs, options, fileLayout(options), plan);
        QCOMPARE(error, QStringLiteral("Frames 10 to %1 are not inside the take 13_29 (0 to %2).").arg(frames).arg(frames - 1));
        // A take with neither motion nor a way to read it has nothing to export.
        const std::vector<ExportSource> empty{ExportSource{nullptr, QStringLiteral("gone"), &mCuts, {}}};
        QVERIFY(planFiles(empty, {{0, QStringLiteral("gone"), 1, QString(), 0, 9}}, options, fileLayout(options), plan)
                    .contains(QStringLiteral("no motion loaded")));
    }

    void conflictsListEachExistingFileOnce()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QDir dir(tmp.path());
        FilePlan plan;
        plan.names = {QStringLiteral("a.glb"), QStringLiteral("a.glb"), QStringLiteral("b.glb")};
        QVERIFY(conflictsOf(dir, plan, true).isEmpty());
        QFile existing(dir.absoluteFilePath(QStringLiteral("a.glb")));
        QVERIFY(existing.open(QIODevice::WriteOnly));
        existing.close();
        QCOMPARE(conflictsOf(dir, plan, true), QStringList{QStringLiteral("a.glb")});
        QCOMPARE(conflictsOf(dir, plan, false), QStringList({QStringLiteral("manifest.json"), QStringLiteral("a.glb")}));
        QVERIFY(conflictMessage(dir, conflictsOf(dir, plan, true)).endsWith(QStringLiteral("such as a.glb.")));
    }

    void lazyLoadingReadsOnlyTakesNotInMemory()
    {
        int reads = 0;
        ExportSource lazy{nullptr, QStringLiteral("13_29"), &mCuts, [&](Take &take, QString *) {
                              ++reads;
                              take = mTake;
                              return true;
                          }};
        Take loaded;
        QString error;
        QCOMPARE(takeOf(lazy, loaded, error), &loaded);
        QCOMPARE(reads, 1);
        QCOMPARE(loaded.motion.frameCount(), mTake.motion.frameCount());
        QCOMPARE(takeOf(inMemory().front(), loaded, error), &mTake); // in memory: not read again
        QCOMPARE(reads, 1);

        ExportSource broken{nullptr, QStringLiteral("broken"), &mCuts, [](Take &, QString *why) {
                                *why = QStringLiteral("truncated");
                                return false;
                            }};
        QVERIFY(takeOf(broken, loaded, error) == nullptr);
        QCOMPARE(error, QStringLiteral("Cannot read broken: truncated"));
        ExportSource empty{nullptr, QStringLiteral("empty"), &mCuts, [](Take &, QString *) { return true; }};
        QVERIFY(takeOf(empty, loaded, error) == nullptr);
        QVERIFY(error.contains(QStringLiteral("no motion loaded")));
    }

    /** Writing a take's clips: each file as planned, read back with its frames, one manifest entry each. */
    void writingATakesClips()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QDir dir(tmp.path());
        const QList<Job> jobs{{0, QStringLiteral("13_29"), 1, QStringLiteral("stand"), 0, 119},
                              {0, QStringLiteral("13_29"), 2, QStringLiteral("jump"), 120, 359}};
        ExportOptions options;
        const FileLayout layout = fileLayout(options);
        FilePlan plan;
        QCOMPARE(planFiles(inMemory(), jobs, options, layout, plan), QString());
        QList<ExportedClip> written;
        QCOMPARE(writeTakeClips(mTake, jobs, 0, jobs.size(), plan, dir, options, layout, written), QString());
        QCOMPARE(written.size(), 2);
        for (qsizetype i = 0; i < jobs.size(); ++i) {
            QCOMPARE(written[i].file, plan.names[i]);
            QCOMPARE(written[i].frames, jobs[i].last - jobs[i].first + 1);
            QCOMPARE(written[i].format, QStringLiteral("bvh"));
            Take back;
            LoadError error;
            QVERIFY2(readTake(dir.absoluteFilePath(written[i].file), back, error), qPrintable(error.toString()));
            QCOMPARE(back.motion.frameCount(), written[i].frames);
        }
        // A job past the end of the take as read now (its file changed on disk) stops the writing.
        const QList<Job> tooLong{{0, QStringLiteral("13_29"), 1, QString(), 0, mTake.motion.frameCount() + 5}};
        FilePlan longPlan;
        longPlan.names = {QStringLiteral("long.bvh")};
        QVERIFY(writeTakeClips(mTake, tooLong, 0, 1, longPlan, dir, options, layout, written).contains(QStringLiteral("not inside")));
    }

    void manifestKeepsEarlierEntriesWhoseFilesRemain()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QDir dir(tmp.path());
        for (const char *name : {"kept.bvh", "Rewritten.bvh"}) {
            QFile f(dir.absoluteFilePath(QLatin1String(name)));
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        ExportedClip kept, rewritten, deleted, fresh;
        kept.file = QStringLiteral("kept.bvh");
        rewritten.file = QStringLiteral("Rewritten.bvh");
        deleted.file = QStringLiteral("deleted.bvh");
        fresh.file = QStringLiteral("rewritten.bvh");
        fresh.take = QStringLiteral("new");
        const QList<ExportedClip> merged = mergedManifest({kept, rewritten, deleted}, {fresh}, {QStringLiteral("rewritten.bvh")}, dir);
        QCOMPARE(merged.size(), 2);
        QCOMPARE(merged[0].file, QStringLiteral("kept.bvh"));
        QCOMPARE(merged[1].take, QStringLiteral("new"));
    }
};

QTEST_GUILESS_MAIN(TestClipExportSteps)
#include "tst_clipexportsteps.moc"
