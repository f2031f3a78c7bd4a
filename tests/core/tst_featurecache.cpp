// SPDX-License-Identifier: GPL-3.0-or-later
// The feature cache: the container (round trip, truncated, foreign, other version, damaged),
// a take's cache against the values computed from its motion, and a project opened from its
// caches (fresh, touched, changed, broken cache, missing source) giving what parsing gives.
#include "cachedprojecthelpers.h"

#include "analysis/bonedirections.h"
#include "library/cachedlibrary.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectcache.h"
#include "library/projectlibrary.h"
#include "io/featurecachefile.h"
#include "io/filestamp.h"
#include "io/sha256.h"
#include "io/sourceindex.h"
#include "retrieval/similaritysearch.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

QByteArray sampleFile()
{
    FeatureCacheWriter w;
    w.addSection(1, featurecache::pack(std::vector<float>{1.f, 2.f, 3.f}));
    w.addSection(7, QByteArrayLiteral("seven"));
    return w.toBytes(sampleCacheHeader());
}

} // namespace

class TestFeatureCache : public QObject {
    Q_OBJECT
private slots:
    void containerRoundTrip()
    {
        FeatureCacheReader r;
        QString why;
        QVERIFY2(r.openBytes(sampleFile(), &why), qPrintable(why));
        QCOMPARE(r.header(), sampleCacheHeader());
        QByteArray s1, s7;
        QVERIFY(r.section(1, s1, &why));
        std::vector<float> v;
        QVERIFY(featurecache::unpack(s1, v));
        QCOMPARE(v, (std::vector<float>{1.f, 2.f, 3.f}));
        QVERIFY(r.section(7, s7, &why));
        QCOMPARE(s7, QByteArrayLiteral("seven"));
        QVERIFY(!r.hasSection(2));
        QVERIFY(!r.section(2, s7, &why));
    }

    void truncatedIsRefused()
    {
        const QByteArray bytes = sampleFile();
        for (qsizetype n = 0; n < bytes.size(); ++n) {
            FeatureCacheReader r;
            QString why;
            QVERIFY2(!r.openBytes(bytes.left(n), &why), qPrintable(QString::number(n)));
            QVERIFY(!why.isEmpty());
        }
        // Bytes appended: the recorded size no longer matches either.
        FeatureCacheReader r;
        QString why;
        QVERIFY(!r.openBytes(bytes + "x", &why));
        QVERIFY2(why.contains(QLatin1String("size")), qPrintable(why));
    }

    void foreignAndOtherVersionsAreRefused()
    {
        QString why;
        FeatureCacheReader r;
        QVERIFY(!r.openBytes(fileBytes(dataPath(QStringLiteral("cmu/bvh/13_30.bvh"))), &why));
        QVERIFY2(why.contains(QLatin1String("not a MocapCut feature cache")), qPrintable(why));
        QByteArray newer = sampleFile();
        newer[8] = char(featurecache::kVersion + 1);
        QVERIFY(!r.openBytes(newer, &why));
        QVERIFY2(why.contains(QLatin1String("version")), qPrintable(why));
    }

    void damagedBytesAreCaught()
    {
        const QByteArray bytes = sampleFile();
        // Every single flipped byte is caught: by the magic, version, size, header digest or a section digest.
        for (qsizetype at = 0; at < bytes.size(); ++at) {
            QByteArray damaged = bytes;
            damaged[at] = char(damaged[at] ^ 0x01);
            FeatureCacheReader r;
            QString why;
            bool ok = r.openBytes(damaged, &why);
            QByteArray s;
            if (ok)
                ok = r.section(1, s, &why) && r.section(7, s, &why);
            QVERIFY2(!ok, qPrintable(QStringLiteral("flip at %1 not caught").arg(at)));
        }
    }

    void takeCacheMatchesComputedValues()
    {
        QTemporaryDir dir;
        TakeData t;
        LoadError e;
        QVERIFY2(loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), t, e), qPrintable(e.toString()));
        const QString file = cacheFilePath(dir.path(), t.source.sha256, boneMapKey(std::nullopt));
        QString why;
        QVERIFY2(writeTakeCache(file, t, &why), qPrintable(why));
        CachedTake c;
        QVERIFY2(readTakeCache(file, t.source.sha256, "auto", CacheFeatures | CacheSequence | CacheLabelSamples, c, &why), qPrintable(why));
        QCOMPARE(c.header.frameCount, 4593);
        QCOMPARE(c.header.frameTime, t.take.motion.frameTime());
        QVERIFY(c.features);
        QCOMPARE(c.features->angles, t.features->angles);
        QCOMPARE(c.features->q, t.features->q);
        QVERIFY(c.features->boneMap == t.features->boneMap);
        const FeatureSequence seq = SequencePreparer().downsample(*t.features);
        QCOMPARE(c.sequence.values, seq.values);
        QCOMPARE(c.sequence.step, seq.step);
        QCOMPARE(c.sequence.firstFrame, seq.firstFrame);
        const LabelSamples ls = LabelLibrary::samplesOf(*t.features, computeBoneDirections(t.take, t.features->boneMap),
                                                        restBoneLengths(t.take, t.features->boneMap));
        QVERIFY(c.labelSamples);
        QCOMPARE(c.labelSamples->means, ls.means);
        QCOMPARE(c.labelSamples->changePoints, ls.changePoints);
        QCOMPARE(c.labelSamples->changePointRatios, ls.changePointRatios);
        QCOMPARE(ls.changePointRatios.size(), ls.changePoints.size());
        for (float r : ls.changePointRatios)
            QVERIFY(r >= 1.0f); // every kept change point saves at least the penalty
        QVERIFY(c.labelSamples->hasSplitPoints);
        QCOMPARE(c.labelSamples->splitPoints, ls.splitPoints);
        QVERIFY(ls.splitPoints.size() > ls.changePoints.size());
        QCOMPARE(c.labelSamples->m, ls.m);
        QCOMPARE(c.labelSamples->boneLengths, ls.boneLengths);
        QCOMPARE(int(ls.boneLengths.size()), kFeatureBoneCount);
        {
            // A cache written before split points were kept (no such section) still reads, without them.
            FeatureCacheReader reader;
            QVERIFY2(reader.open(file, &why), qPrintable(why));
            FeatureCacheWriter older;
            for (quint32 id : {cachesection::kAngles, cachesection::kQ, cachesection::kBoneMap, cachesection::kSequence,
                               cachesection::kLabelSamples}) {
                QByteArray bytes;
                QVERIFY2(reader.section(id, bytes, &why), qPrintable(why));
                older.addSection(id, std::move(bytes));
            }
            const QString olderFile = dir.filePath(QStringLiteral("older.cache"));
            QVERIFY2(older.writeFile(olderFile, reader.header(), &why), qPrintable(why));
            CachedTake o;
            QVERIFY2(readTakeCache(olderFile, t.source.sha256, "auto", CacheLabelSamples, o, &why), qPrintable(why));
            QVERIFY(o.labelSamples);
            QVERIFY(!o.labelSamples->hasSplitPoints);
            QVERIFY(o.labelSamples->splitPoints.empty());
            QCOMPARE(o.labelSamples->changePoints, ls.changePoints);
            QVERIFY(o.labelSamples->changePointRatios.empty());
            // What the cache lacks comes from the take's features, as when it is written now.
            LabelSamples completed = *o.labelSamples;
            LabelLibrary::completeFromFeatures(*t.features, completed);
            QCOMPARE(completed.changePoints, ls.changePoints);
            QCOMPARE(completed.changePointRatios, ls.changePointRatios);
            QCOMPARE(completed.splitPoints, ls.splitPoints);
            QVERIFY(completed.hasSplitPoints);
            QVERIFY(o.labelSamples->boneLengths.empty()); // the performer is not known
        }
        // Another source or another bone map: the same file is not theirs.
        QVERIFY(!readTakeCache(file, QByteArray(64, 'b'), "auto", CacheHeaderOnly, c, &why));
        QVERIFY(!readTakeCache(file, t.source.sha256, "0123456789abcdef", CacheHeaderOnly, c, &why));
        QVERIFY2(why.contains(QLatin1String("another")), qPrintable(why));
    }

    void projectOpensFromCacheAsWhenParsed()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeCuratedPairProject(dir, sources);
        NoteLog log;
        CachedProject cp;
        LoadError e;
        QVERIFY(openCachedProject(path, log.options, cp, e));
        QCOMPARE(cp.pending.size(), size_t(2)); // no cache yet
        QCOMPARE(analyseCachedTakes(cp), 2);
        QVERIFY(cp.pending.empty());

        CachedProject again;
        QVERIFY(openCachedProject(path, log.options, again, e));
        QVERIFY(again.pending.empty());
        QVERIFY(log.notes.isEmpty());
        LoadedProject parsed;
        QVERIFY(loadProject(path, parsed, e));
        for (size_t i = 0; i < 2; ++i) {
            const TakeData &c = again.loaded.data.takes[i];
            const TakeData &p = parsed.data.takes[i];
            QVERIFY(c.take.motion.frameCount() == 0); // nothing parsed
            QCOMPARE(c.source, p.source);
            QCOMPARE(c.cuts, p.cuts);
            QCOMPARE(c.frameTime, p.take.motion.frameTime());
        }

        // Similarity search from the caches finds what it finds on the parsed project.
        Project project;
        applyLoadedProject(project, std::move(parsed));
        const SimilarityLibrary fromParse = similarityLibraryOf(project);
        const SimilarityLibrary fromCache = cachedSimilarityLibrary(again);
        SearchOptions so;
        const SimilarityQuery q{0, 500, 900};
        const auto a = SimilaritySearch(fromParse).run(q, so);
        const auto b = SimilaritySearch(fromCache).run(q, so);
        QVERIFY(!a.empty());
        QCOMPARE(b.size(), a.size());
        for (size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(b[i].take, a[i].take);
            QCOMPARE(b[i].first, a[i].first);
            QCOMPARE(b[i].last, a[i].last);
            QCOMPARE(b[i].distance, a[i].distance);
        }

        // The library detector from the cached samples proposes what it proposes from the motion.
        const LabelLibrary libParse = LabelLibrary::build(curatedTakesOf(project, project.take(1)));
        const LabelLibrary libCache = LabelLibrary::build(cachedCuratedTakes(again, 1));
        QVERIFY(!libParse.isEmpty());
        QCOMPARE(libCache.vocabulary(), libParse.vocabulary());
        const MotionDocument *target = project.take(1);
        const LibraryProposal pa = libParse.propose(*target->features(), computeBoneDirections(target->take(), target->features()->boneMap),
                                                    restBoneLengths(target->take(), target->features()->boneMap));
        CachedTake samples;
        QVERIFY(readCachedParts(again, 1, CacheLabelSamples, samples));
        const LibraryProposal pb = libCache.propose(*samples.labelSamples);
        QCOMPARE(pb.cuts, pa.cuts);
        QCOMPARE(pb.clips.size(), pa.clips.size());
        for (size_t i = 0; i < pa.clips.size(); ++i)
            QCOMPARE(pb.clips[i].label, pa.clips[i].label);
    }

    void touchedSourceIsHashedNotParsed()
    {
        CachedPairProject project;
        // A new modification time, the same bytes.
        QFile f(project.sources[0]);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(60), QFileDevice::FileModificationTime));
        f.close();
        CachedProject again;
        QVERIFY(openCachedProject(project.path, {}, again, project.error));
        QVERIFY(again.pending.empty());
        QCOMPARE(again.loaded.data.takes[0].source.state, SourceState::Ok);
        // ... and the cache now records the new time.
        CachedTake c;
        QVERIFY(readTakeCache(again.cacheFiles[0], again.loaded.data.takes[0].source.sha256, "auto", CacheHeaderOnly, c, nullptr));
        qint64 size = 0, modified = 0;
        QVERIFY(sourceStamp(project.sources[0], size, modified));
        QCOMPARE(c.header.sourceModifiedMs, modified);
    }

    void changedSourceIsAnalysedAgain()
    {
        CachedPairProject project;
        // Other bytes: the second take replaced by a shorter one.
        QVERIFY(QFile::remove(project.sources[1]));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), project.sources[1]));
        CachedProject again;
        QVERIFY(openCachedProject(project.path, {}, again, project.error));
        QCOMPARE(again.pending, std::vector<int>{1});
        QCOMPARE(analyseCachedTakes(again), 1);
        const TakeData &t = again.loaded.data.takes[1];
        QCOMPARE(t.source.state, SourceState::Changed);
        QCOMPARE(t.cuts.frameCount(), 2466);
        QVERIFY(!again.loaded.warnings.isEmpty());
    }

    /** A source that changed is hashed on the first open after the change, and never again (the source index knows it). */
    void changedSourceIsHashedOnceThenNotAgain()
    {
        CachedPairProject project;
        CachedProject unchanged;
        QVERIFY(openCachedProject(project.path, {}, unchanged, project.error));
        QCOMPARE(unchanged.hashedSources, 0);
        // Other bytes under the second take's name; the project still records the old hash.
        QVERIFY(QFile::remove(project.sources[1]));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), project.sources[1]));
        CachedProject first;
        QVERIFY(openCachedProject(project.path, {}, first, project.error));
        QCOMPARE(first.hashedSources, 1);
        QCOMPARE(first.pending, std::vector<int>{1});
        QCOMPARE(analyseCachedTakes(first), 1);
        for (int open = 0; open < 2; ++open) {
            CachedProject again;
            QVERIFY(openCachedProject(project.path, {}, again, project.error));
            QCOMPARE(again.hashedSources, 0);
            QVERIFY(again.pending.empty());
            const TakeData &t = again.loaded.data.takes[1];
            QCOMPARE(t.source.state, SourceState::Changed);
            QCOMPARE(t.cuts.frameCount(), 2466);
            QCOMPARE(t.source.sha256, sha256OfFile(project.sources[1]));
            QCOMPARE(again.loaded.data.takes[1].source.sha256 != project.cached.loaded.data.takes[1].source.sha256, true);
        }
        // Changed again: hashed (and analysed) once more, then known.
        QVERIFY(QFile::remove(project.sources[1]));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_31.bvh")), project.sources[1]));
        CachedProject third;
        QVERIFY(openCachedProject(project.path, {}, third, project.error));
        QCOMPARE(third.hashedSources, 1);
        QCOMPARE(analyseCachedTakes(third), 1);
        CachedProject fourth;
        QVERIFY(openCachedProject(project.path, {}, fourth, project.error));
        QCOMPARE(fourth.hashedSources, 0);
        QVERIFY(fourth.pending.empty());
        QCOMPARE(fourth.loaded.data.takes[1].source.sha256, sha256OfFile(project.sources[1]));
    }

    /** Touched (same bytes, new time): hashed once, the cache restamped, not hashed on the next open. */
    void touchedSourceIsHashedOnce()
    {
        CachedPairProject project;
        QFile f(project.sources[0]);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(120), QFileDevice::FileModificationTime));
        f.close();
        CachedProject first;
        QVERIFY(openCachedProject(project.path, {}, first, project.error));
        QCOMPARE(first.hashedSources, 1);
        QVERIFY(first.pending.empty());
        CachedProject second;
        QVERIFY(openCachedProject(project.path, {}, second, project.error));
        QCOMPARE(second.hashedSources, 0);
        QCOMPARE(second.loaded.data.takes[0].source.state, SourceState::Ok);
    }

    /** A damaged source index is a note and an empty index (hash again), never a wrong hash. */
    void damagedSourceIndexIsIgnored()
    {
        CachedPairProject project;
        QVERIFY(QFile::remove(project.sources[1]));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), project.sources[1]));
        CachedProject first;
        QVERIFY(openCachedProject(project.path, {}, first, project.error));
        analyseCachedTakes(first);
        const QString indexFile = sourceIndexPath(first.cacheDir);
        QByteArray bytes = fileBytes(indexFile);
        QVERIFY(bytes.size() > 40);
        SourceIndex index;
        QString why;
        QVERIFY2(index.loadBytes(bytes, &why), qPrintable(why));
        QCOMPARE(index.size(), 2); // both takes were hashed once: the first open found no cache
        FileStamp now;
        QVERIFY(regularFileStamp(project.sources[1], now));
        QCOMPARE(index.lookUp(project.sources[1], now.size, now.modifiedMs), sha256OfFile(project.sources[1]));
        QVERIFY(index.lookUp(project.sources[1], now.size + 1, now.modifiedMs).isEmpty()); // another size: not trusted
        // Every flipped byte is caught by the checksum (or the magic).
        QCOMPARE(firstUncaughtFlip<SourceIndex>(bytes), qsizetype(-1));
        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x04);
        QVERIFY(writeFileBytes(indexFile, bytes));
        NoteLog log;
        CachedProject again;
        QVERIFY(openCachedProject(project.path, log.options, again, project.error));
        QCOMPARE(again.hashedSources, 1);
        QVERIFY(again.pending.empty()); // the cache of the new content is found through the hash
        QCOMPARE(log.notes.size(), 1);
        QVERIFY2(log.notes[0].contains(QLatin1String("source index")), qPrintable(log.notes[0]));
        // ... and the rewritten index serves the next open.
        CachedProject third;
        QVERIFY(openCachedProject(project.path, {}, third, project.error));
        QCOMPARE(third.hashedSources, 0);
    }

    /** regularFileStamp() counts the time as QFileInfo does: stamps recorded by either compare equal. */
    void fileStampMatchesQFileInfo()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("t.bvh"));
        QVERIFY(writeFileBytes(file, "x"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.setFileTime(QDateTime::fromMSecsSinceEpoch(1700000000123), QFileDevice::FileModificationTime));
        f.close();
        FileStamp stamp;
        QVERIFY(regularFileStamp(file, stamp));
        QCOMPARE(stamp.size, qint64(1));
        QCOMPARE(stamp.modifiedMs, QFileInfo(file).lastModified().toMSecsSinceEpoch());
        QCOMPARE(stamp.modifiedMs, qint64(1700000000123));
        QVERIFY(!regularFileStamp(dir.path(), stamp));         // a folder
        QVERIFY(!regularFileStamp(dir.filePath(QStringLiteral("none")), stamp));
    }

    void brokenCacheIsRebuiltWithANote()
    {
        CachedPairProject project;
        const QString file = project.cached.cacheFiles[0];
        const QByteArray good = fileBytes(file);
        NoteLog log;
        // Truncated: caught when the header is read.
        QVERIFY(writeFileBytes(file, good.left(good.size() / 2)));
        CachedProject again;
        QVERIFY(openCachedProject(project.path, log.options, again, project.error));
        QCOMPARE(again.pending, std::vector<int>{0});
        QCOMPARE(log.notes.size(), 1);
        QVERIFY2(log.notes[0].contains(QLatin1String("rebuilt")), qPrintable(log.notes[0]));
        QCOMPARE(analyseCachedTakes(again), 1);
        QCOMPARE(fileBytes(file).size(), good.size());
        // A damaged feature section: caught when it is read, and the take goes back to pending.
        QByteArray damaged = good;
        damaged[damaged.size() - 100] = char(damaged[damaged.size() - 100] ^ 0x10);
        QVERIFY(writeFileBytes(file, damaged));
        log.notes.clear();
        CachedProject third;
        QVERIFY(openCachedProject(project.path, log.options, third, project.error));
        QVERIFY(third.pending.empty());
        CachedTake c;
        QVERIFY(!readCachedParts(third, 0, CacheFeatures | CacheSequence | CacheLabelSamples, c));
        QCOMPARE(third.pending, std::vector<int>{0});
        QCOMPARE(log.notes.size(), 1);
        // A foreign file under the cache's name.
        QVERIFY(writeFileBytes(file, fileBytes(project.sources[0]).left(4096)));
        CachedProject fourth;
        QVERIFY(openCachedProject(project.path, log.options, fourth, project.error));
        QCOMPARE(fourth.pending, std::vector<int>{0});
    }

    void missingSourceOpensFromCache()
    {
        CachedPairProject project;
        QVERIFY(QFile::remove(project.sources[0]));
        CachedProject again;
        QVERIFY(openCachedProject(project.path, {}, again, project.error));
        QVERIFY(again.pending.empty());
        const TakeData &t = again.loaded.data.takes[0];
        QCOMPARE(t.source.state, SourceState::Missing);
        QCOMPARE(t.cuts.cutCount(), 3);
        QCOMPARE(t.frameTime, 0.0083333); // as the file says
        CachedTake c;
        QVERIFY(readCachedParts(again, 0, CacheFeatures, c));
        QCOMPARE(c.features->frameCount, 4593);
        // Without its cache either, it is missing as before (cuts kept, no features).
        QVERIFY(QFile::remove(again.cacheFiles[0]));
        CachedProject third;
        QVERIFY(openCachedProject(project.path, {}, third, project.error));
        QVERIFY(third.cacheFiles[0].isEmpty());
        QCOMPARE(third.loaded.data.takes[0].source.state, SourceState::Missing);
        QCOMPARE(third.loaded.data.takes[0].cuts.cutCount(), 3);
    }

    void userCacheLocationIsShared()
    {
        const QString a = featureCacheDir(QStringLiteral("/x/a.mocapcut"), CacheLocation::UserCache);
        QCOMPARE(a, featureCacheDir(QStringLiteral("/y/b.mocapcut"), CacheLocation::UserCache));
        QCOMPARE(featureCacheDir(QStringLiteral("/x/a.mocapcut"), CacheLocation::BesideProject), QStringLiteral("/x/a.mocapcut-cache"));
    }
};

QTEST_GUILESS_MAIN(TestFeatureCache)
#include "tst_featurecache.moc"
