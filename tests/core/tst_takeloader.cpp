// SPDX-License-Identifier: GPL-3.0-or-later
// Lazy takes: a project opened from its feature caches holds no motion; TakeLoader reads a
// take when it is shown, keeps the last few within the budget, gives a missing source its
// cached chart, and analyses takes without a cache in the background.
#include "cachedprojecthelpers.h"

#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectexport.h"
#include "library/projectlibrary.h"
#include "project/projectcache.h"
#include "project/takeloader.h"
#include "retrieval/similaritysearch.h"

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** A project of three CMU takes (copies, so they can be deleted) in dir; with cache, its feature cache built. */
QString makeProject(const QTemporaryDir &dir, QStringList &sources, bool cache)
{
    TakeProjectSetup setup;
    setup.buildCache = cache;
    return makeTakeProject(dir, {"13_29", "13_30", "14_20"}, sources, setup);
}

/** A project from makeProject() with the document and loader the editor keeps for it (not opened yet). */
struct LazyProject {
    QTemporaryDir dir;
    QStringList sources;
    QString path;
    Project project;
    TakeLoader loader;
    explicit LazyProject(bool cache = true) : path(makeProject(dir, sources, cache)), loader(&project) {}
};

/** Opens path into project as the editor does. */
void open(const QString &path, Project &project, TakeLoader &loader)
{
    CachedProject cache;
    LoadError e;
    QVERIFY(openCachedProject(path, {}, cache, e));
    applyLoadedProject(project, cache.loaded);
    loader.adoptCache(std::move(cache));
}

} // namespace

class TestTakeLoader : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }

    void showReadsOnlyTheShownTake()
    {
        LazyProject lazy;
        auto &[dir, sources, path, project, loader] = lazy;
        open(path, project, loader);
        QCOMPARE(project.takeCount(), 3);
        for (const MotionDocument *d : project.takes()) {
            QVERIFY(!d->isMotionLoaded());
            QVERIFY(d->frameCount() > 0);
            QCOMPARE(d->frameTime(), 0.0083333); // from the cache, before any motion
        }
        QSignalSpy finished(&loader, &TakeLoader::loadingFinished);
        MotionDocument *first = project.take(0);
        QSignalSpy resets(first, &MotionDocument::reset);
        loader.show(first);
        QVERIFY(loader.isLoading(first));
        loader.waitForLoad(first);
        QVERIFY(!loader.isLoading(first));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(resets.count(), 1);
        QVERIFY(first->isMotionLoaded());
        QCOMPARE(first->motion().frameCount(), 4593);
        QVERIFY(first->features());
        QVERIFY(first->detection());
        QVERIFY(!first->isModified()); // reading the motion is not an edit
        QVERIFY(!project.take(1)->isMotionLoaded());
        QVERIFY(!project.take(2)->isMotionLoaded());
    }

    /** Shown, a take has its cached chart data at once; the motion arrives later with the same values. */
    void showPutsTheCachedChartInBeforeTheMotion()
    {
        LazyProject lazy;
        auto &[dir, sources, path, project, loader] = lazy;
        open(path, project, loader);
        MotionDocument *doc = project.take(1);
        QVERIFY(!doc->features());
        QSignalSpy finished(&loader, &TakeLoader::loadingFinished);
        loader.show(doc);
        QVERIFY(loader.isLoading(doc)); // the motion is still on its way ...
        QVERIFY(!doc->isMotionLoaded());
        QCOMPARE(finished.count(), 0);
        QVERIFY(doc->features());        // ... and the chart has its data
        QCOMPARE(doc->features()->frameCount, 2466);
        QVERIFY(doc->detection());
        QCOMPARE(int(doc->detection()->filtered.size()), 2466);
        const std::vector<float> cachedQ = doc->features()->q;
        const std::vector<float> cachedFiltered = doc->detection()->filtered;
        loader.waitForIdle();
        QCOMPARE(finished.count(), 1);
        QVERIFY(doc->isMotionLoaded());
        QCOMPARE(doc->features()->q, cachedQ); // what the parse computes
        QCOMPARE(doc->detection()->filtered, cachedFiltered);
    }

    void editsSurviveTheRead()
    {
        LazyProject lazy;
        auto &[dir, sources, path, project, loader] = lazy;
        open(path, project, loader);
        MotionDocument *doc = project.take(1);
        loader.show(doc);
        // The user cuts while the motion is still being read.
        QVERIFY(doc->insertCut(1000).ok());
        loader.waitForIdle();
        QVERIFY(doc->isMotionLoaded());
        QVERIFY(doc->indexOfCut(1000) >= 0);
        QVERIFY(doc->isModified());
        QVERIFY(doc->undoStack()->canUndo());
    }

    void budgetDropsTheLeastRecentlyShown()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeProject(dir, sources, true);
        TakeLoader::setKeptTakesSetting(1);
        Project project;
        TakeLoader loader(&project);
        open(path, project, loader);
        for (int i = 0; i < 3; ++i) {
            loader.show(project.take(i));
            loader.waitForIdle();
        }
        // Shown: take 2; kept besides it: take 1; dropped: take 0 (its cuts and features stay).
        QVERIFY(project.take(2)->isMotionLoaded());
        QVERIFY(project.take(1)->isMotionLoaded());
        QVERIFY(!project.take(0)->isMotionLoaded());
        QVERIFY(project.take(0)->features());
        QCOMPARE(loader.motionBytes(), qint64(project.take(1)->motion().data().size() + project.take(2)->motion().data().size()) * 4);
        // A budget smaller than one take keeps only the shown one.
        TakeLoader::setMotionBudgetMbSetting(1);
        loader.show(project.take(0));
        loader.waitForIdle();
        QVERIFY(project.take(0)->isMotionLoaded());
        QVERIFY(!project.take(1)->isMotionLoaded());
        QVERIFY(!project.take(2)->isMotionLoaded());
    }

    void missingSourceShowsTheCachedChart()
    {
        LazyProject lazy;
        auto &[dir, sources, path, project, loader] = lazy;
        QVERIFY(QFile::remove(sources[1]));
        open(path, project, loader);
        MotionDocument *doc = project.take(1);
        QCOMPARE(doc->sourceState(), SourceState::Missing);
        loader.show(doc);
        loader.waitForIdle();
        QVERIFY(!doc->isMotionLoaded());
        QVERIFY(doc->features());
        QCOMPARE(doc->features()->frameCount, 2466);
        QVERIFY(doc->detection());
        // Locate brings the motion back, as before.
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), sources[1]));
        QVERIFY(doc->relocate(sources[1]));
        QVERIFY(doc->isMotionLoaded());
        QCOMPARE(doc->sourceState(), SourceState::Ok);
    }

    void takesWithoutACacheAreAnalysedInTheBackground()
    {
        LazyProject lazy(false);
        auto &[dir, sources, path, project, loader] = lazy;
        QSignalSpy progress(&loader, &TakeLoader::analysisProgress);
        QSignalSpy done(&loader, &TakeLoader::analysisFinished);
        open(path, project, loader);
        QVERIFY(loader.isAnalysing());
        loader.waitForIdle();
        QCOMPARE(done.count(), 1);
        QCOMPARE(done.first().first().toInt(), 3);
        QCOMPARE(progress.count(), 3);
        QCOMPARE(QDir(featureCacheDir(path, CacheLocation::BesideProject)).entryList({QStringLiteral("*.mcfc")}, QDir::Files).size(), 3);
        for (const MotionDocument *d : project.takes()) {
            QVERIFY(!d->isMotionLoaded()); // analysed, not kept
            QCOMPARE(d->frameTime(), 0.0083333);
        }
        // Next time the project opens with nothing to analyse.
        Project again;
        TakeLoader second(&again);
        open(path, again, second);
        QVERIFY(!second.isAnalysing());
    }

    void libraryWorkUsesTheCacheOfTakesNotShown()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeProject(dir, sources, true);
        LoadedProject parsed;
        LoadError e;
        QVERIFY(loadProject(path, parsed, e));
        Project full;
        applyLoadedProject(full, std::move(parsed));
        Project lazy;
        TakeLoader loader(&lazy);
        open(path, lazy, loader);
        // Curate take 0 in both (confirmed cuts, labels), as the user would.
        for (Project *p : {&full, &lazy}) {
            MotionDocument *d = p->take(0);
            QVERIFY(d->insertCut(469).ok());
            QVERIFY(d->insertCut(1213).ok());
            // The detector's candidates rejected (a take with one left is still under review)
            QList<int> candidates;
            for (const Cut &c : d->cutList().cuts())
                if (!c.isConfirmed())
                    candidates << c.frame;
            for (int frame : candidates)
                QVERIFY(d->removeCut(frame).ok());
            // and two labelled clips, each starting at a confirmed cut (or the take's start): the
            // minimum a curated take needs.
            QVERIFY(d->setClipLabel(0, QStringLiteral("JumpJack")).ok());
            QVERIFY(d->setClipLabel(d->cutList().clipAt(469), QStringLiteral("Twist")).ok());
        }
        QVERIFY(!lazy.take(0)->isMotionLoaded());
        const SearchOptions so;
        const auto a = SimilaritySearch(similarityLibraryOf(full)).run({0, 500, 900}, so);
        const auto b = SimilaritySearch(similarityLibraryOf(lazy)).run({0, 500, 900}, so);
        QVERIFY(!a.empty());
        QCOMPARE(b.size(), a.size());
        for (size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(b[i].take, a[i].take);
            QCOMPARE(b[i].first, a[i].first);
            QCOMPARE(b[i].distance, a[i].distance);
        }
        QVERIFY(isCurated(*lazy.take(0)));
        const std::vector<CuratedTake> fromFull = curatedTakesOf(full);
        const std::vector<CuratedTake> fromLazy = curatedTakesOf(lazy);
        QCOMPARE(fromLazy.size(), size_t(1));
        QVERIFY(fromLazy[0].samples);
        QCOMPARE(fromLazy[0].cuts, fromFull[0].cuts);
        QCOMPARE(LabelLibrary::build(fromLazy).vocabulary(), LabelLibrary::build(fromFull).vocabulary());
        QVERIFY(!lazy.take(0)->isMotionLoaded()); // none of it read the motion
    }

    void exportReadsTheTakesNotShown()
    {
        LazyProject lazy;
        auto &[dir, sources, path, project, loader] = lazy;
        open(path, project, loader);
        loader.show(project.take(0));
        loader.waitForIdle();
        int clips = 0;
        for (const MotionDocument *d : project.takes())
            clips += d->clipCount();
        const QString out = dir.filePath(QStringLiteral("clips"));
        const ExportResult r = exportProject(project, out, ExportOptions());
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), clips);
        // The exported frames are the takes' own: a clip of the last take has its frame count.
        const MotionDocument *last = project.take(2);
        QVERIFY(!last->isMotionLoaded()); // read for the export only
        QCOMPARE(r.clips.last().frames, last->clip(last->clipCount() - 1).frameCount());
    }

    /**
     * Export All Takes of a lazy project goes take by take: when a take is done its clips are
     * all written and the next take's none (its motion is read only then), the progress hears
     * of every take, and stopping after the first leaves its clips and a manifest of them only.
     */
    void exportGoesTakeByTakeAndStops()
    {
        LazyProject lazy;
        Project &project = lazy.project; // captured below: a structured binding cannot be (C++17)
        open(lazy.path, project, lazy.loader);
        const QTemporaryDir &dir = lazy.dir;
        const QString out = dir.filePath(QStringLiteral("clips"));
        ExportOptions options;
        options.nameTemplate = QStringLiteral("{take}_{index:02}");
        const auto filesOf = [&](int take) {
            return QDir(out).entryList({project.take(take)->name() + QStringLiteral("_*.bvh")}, QDir::Files).size();
        };
        QList<int> reported;
        bool inOrder = true;
        const ExportResult r = exportProject(project, out, options, [&](int done, int total) {
            reported << done;
            inOrder = inOrder && total == 3 && filesOf(done - 1) == project.take(done - 1)->clipCount()
                && (done == total || filesOf(done) == 0);
            return true;
        });
        QVERIFY2(r.ok(), qPrintable(r.error));
        QVERIFY(!r.cancelled);
        QCOMPARE(reported, (QList<int>{1, 2, 3}));
        QVERIFY(inOrder);
        for (const MotionDocument *d : project.takes())
            QVERIFY(!d->isMotionLoaded()); // read for the export, and dropped

        const QString stopped = dir.filePath(QStringLiteral("stopped"));
        const ExportResult s = exportProject(project, stopped, options, [](int, int) { return false; });
        QVERIFY2(s.ok(), qPrintable(s.error));
        QVERIFY(s.cancelled);
        QCOMPARE(s.clips.size(), project.take(0)->clipCount());
        QCOMPARE(QDir(stopped).entryList({QStringLiteral("*.bvh")}, QDir::Files).size(), project.take(0)->clipCount());
        QList<ExportedClip> manifest;
        QVERIFY(ClipExporter::readManifest(stopped, manifest));
        QCOMPARE(manifest.size(), project.take(0)->clipCount());
        for (const ExportedClip &c : std::as_const(manifest))
            QCOMPARE(c.take, project.take(0)->name());
    }

    void replacingTheProjectCancelsTheAnalysis()
    {
        LazyProject lazy(false);
        auto &[dir, sources, path, project, loader] = lazy;
        QSignalSpy done(&loader, &TakeLoader::analysisFinished);
        open(path, project, loader);
        loader.clear(); // what opening another project does first
        project.clear();
        QCoreApplication::processEvents();
        QVERIFY(!loader.isAnalysing());
        QCOMPARE(done.count(), 0);
    }
};

QTEST_GUILESS_MAIN(TestTakeLoader)
#include "tst_takeloader.moc"
