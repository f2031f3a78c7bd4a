// SPDX-License-Identifier: GPL-3.0-or-later
// The cache folder's header index (headers.index): opening a project reads its takes' cache
// headers from it while each cache file is the one indexed, and falls back to the files'
// own headers when the index is missing, stale (a cache rewritten, restamped or replaced)
// or damaged, giving the same project as without it.
#include "cachedprojecthelpers.h"

#include "io/cacheheaderindex.h"
#include "project/projectcache.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

bool writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

QString makeProject(const QTemporaryDir &dir, QStringList &sources)
{
    TakeProjectSetup setup;
    setup.curateFirst = true;
    return makeTakeProject(dir, {"13_29", "14_20"}, sources, setup);
}

/** What an open gives that the header decides: per take its cache file, frame time, frame count and source state. */
void compareOpens(const CachedProject &a, const CachedProject &b)
{
    QCOMPARE(a.cacheFiles, b.cacheFiles);
    QCOMPARE(a.pending, b.pending);
    QCOMPARE(a.loaded.data.takes.size(), b.loaded.data.takes.size());
    for (size_t i = 0; i < a.loaded.data.takes.size(); ++i) {
        const TakeData &x = a.loaded.data.takes[i];
        const TakeData &y = b.loaded.data.takes[i];
        QCOMPARE(x.source, y.source);
        QCOMPARE(x.frameTime, y.frameTime);
        QCOMPARE(x.featureMessage, y.featureMessage);
        QCOMPARE(x.featureCacheFile, y.featureCacheFile);
    }
}

} // namespace

class TestCacheHeaderIndex : public QObject {
    Q_OBJECT
private slots:
    void missingIndexIsBuiltThenUsed()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeProject(dir, sources);
        CachedProject built;
        LoadError e;
        QVERIFY(loadCachedProject(path, {}, built, e));
        const QString indexFile = headerIndexPath(built.cacheDir);
        // Written with the caches: the next open reads no cache file's header.
        QVERIFY(QFile::exists(indexFile));
        CachedProject first;
        QVERIFY(openCachedProject(path, {}, first, e));
        QCOMPARE(first.headersRead, 0);
        QVERIFY(first.pending.empty());

        // Without the index every header is read from its file, and the index is written again.
        QVERIFY(QFile::remove(indexFile));
        QStringList notes;
        ProjectCacheOptions options;
        options.log = [&](const QString &n) { notes << n; };
        CachedProject withoutIndex;
        QVERIFY(openCachedProject(path, options, withoutIndex, e));
        QCOMPARE(withoutIndex.headersRead, 2);
        QVERIFY(notes.isEmpty()); // a missing index is not worth a note
        compareOpens(withoutIndex, first);
        QVERIFY(QFile::exists(indexFile));
        CachedProject again;
        QVERIFY(openCachedProject(path, {}, again, e));
        QCOMPARE(again.headersRead, 0);
        compareOpens(again, first);

        // A deleted cache file's entry goes with it: the rebuilt file is read once, then indexed.
        CacheHeaderIndex before;
        QVERIFY(before.load(indexFile));
        QCOMPARE(before.size(), 2);
        QVERIFY(QFile::remove(first.cacheFiles[0]));
        CachedProject deleted;
        QVERIFY(openCachedProject(path, {}, deleted, e));
        QCOMPARE(deleted.pending, std::vector<int>{0});
        CacheHeaderIndex after;
        QVERIFY(after.load(indexFile));
        QCOMPARE(after.size(), 1);
        QCOMPARE(analyseCachedTakes(deleted), 1);
        CachedProject rebuilt;
        QVERIFY(openCachedProject(path, {}, rebuilt, e));
        QCOMPARE(rebuilt.headersRead, 0);
        compareOpens(rebuilt, first);
    }

    void staleEntryFallsBackToTheFile()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeProject(dir, sources);
        CachedProject cp;
        LoadError e;
        QVERIFY(loadCachedProject(path, {}, cp, e));
        const QString file = cp.cacheFiles[1];
        const QByteArray good = fileBytes(file);

        // A foreign file under the cache's name: the indexed header is not used, the take is rebuilt.
        QVERIFY(writeAll(file, fileBytes(sources[1]).left(4096)));
        QStringList notes;
        ProjectCacheOptions options;
        options.log = [&](const QString &n) { notes << n; };
        CachedProject foreign;
        QVERIFY(openCachedProject(path, options, foreign, e));
        QCOMPARE(foreign.pending, std::vector<int>{1});
        QVERIFY(foreign.cacheFiles[1].isEmpty());
        QCOMPARE(notes.size(), 1);
        QVERIFY2(notes[0].contains(QLatin1String("rebuilt")), qPrintable(notes[0]));
        QCOMPARE(analyseCachedTakes(foreign), 1);

        // The rebuilt cache is indexed when it is written: the next open reads no header.
        CachedProject rebuilt;
        QVERIFY(openCachedProject(path, {}, rebuilt, e));
        QCOMPARE(rebuilt.headersRead, 0);
        QVERIFY(rebuilt.pending.empty());
        QCOMPARE(rebuilt.cacheFiles[1], file);

        // The cache file of another source (same size, new inode and time) under this take's
        // name: its own header is read, which names another source, so the take is rebuilt.
        const QString other = cp.cacheFiles[0];
        QVERIFY(QFile::remove(file));
        QVERIFY(QFile::copy(other, file));
        notes.clear();
        CachedProject swapped;
        QVERIFY(openCachedProject(path, options, swapped, e));
        QCOMPARE(swapped.pending, std::vector<int>{1});
        QCOMPARE(swapped.headersRead, 0); // nothing good read from a file
        QCOMPARE(notes.size(), 1);
        QVERIFY2(notes[0].contains(QLatin1String("another source")), qPrintable(notes[0]));

        // The original bytes back as a new file: read from the file once, then from the index.
        QVERIFY(QFile::remove(file));
        QVERIFY(writeAll(file, good));
        CachedProject restored;
        QVERIFY(openCachedProject(path, {}, restored, e));
        QCOMPARE(restored.headersRead, 1);
        QVERIFY(restored.pending.empty());
        CachedProject next;
        QVERIFY(openCachedProject(path, {}, next, e));
        QCOMPARE(next.headersRead, 0);
        compareOpens(next, restored);
    }

    void damagedIndexIsIgnored()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeProject(dir, sources);
        CachedProject cp;
        LoadError e;
        QVERIFY(loadCachedProject(path, {}, cp, e));
        CachedProject reference;
        QVERIFY(openCachedProject(path, {}, reference, e));
        QCOMPARE(reference.headersRead, 0);
        const QString indexFile = headerIndexPath(cp.cacheDir);
        QByteArray bytes = fileBytes(indexFile);
        CacheHeaderIndex index;
        QString why;
        QVERIFY2(index.loadBytes(bytes, &why), qPrintable(why));
        QCOMPARE(index.size(), 2);
        // Every flipped byte is caught by the checksum (or the magic); a truncated file too.
        for (qsizetype at = 0; at < bytes.size(); ++at) {
            QByteArray damaged = bytes;
            damaged[at] = char(damaged[at] ^ 0x04);
            CacheHeaderIndex d;
            QVERIFY2(!d.loadBytes(damaged, &why), qPrintable(QString::number(at)));
            QCOMPARE(d.size(), 0);
        }
        CacheHeaderIndex truncated;
        QVERIFY(!truncated.loadBytes(bytes.left(bytes.size() - 1), &why));
        QCOMPARE(truncated.size(), 0);

        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x04);
        QVERIFY(writeAll(indexFile, bytes));
        QStringList notes;
        ProjectCacheOptions options;
        options.log = [&](const QString &n) { notes << n; };
        CachedProject damaged;
        QVERIFY(openCachedProject(path, options, damaged, e));
        QCOMPARE(damaged.headersRead, 2);
        compareOpens(damaged, reference);
        QCOMPARE(notes.size(), 1);
        QVERIFY2(notes[0].contains(QLatin1String("cache header index")), qPrintable(notes[0]));
        // ... and the rewritten index serves the next open.
        CachedProject third;
        QVERIFY(openCachedProject(path, {}, third, e));
        QCOMPARE(third.headersRead, 0);
        compareOpens(third, reference);

        // Not a regular file (a folder under its name): ignored with a note, the headers read from the files.
        QVERIFY(QFile::remove(indexFile));
        QVERIFY(QDir().mkpath(indexFile));
        notes.clear();
        CachedProject folder;
        QVERIFY(openCachedProject(path, options, folder, e));
        QCOMPARE(folder.headersRead, 2);
        compareOpens(folder, reference);
        QVERIFY(!notes.isEmpty());
    }

    void entryIsUsedOnlyForTheIndexedFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("a.mcfc"));
        QVERIFY(writeAll(file, "first"));
        CacheFileIdentity id;
        QVERIFY(cacheFileIdentity(file, id));
        QCOMPARE(id.size, qint64(5));
        FeatureCacheHeader h;
        h.sourceSha256 = QByteArray(64, 'b');
        h.boneMapKey = QByteArrayLiteral("auto");
        h.sourcePath = QStringLiteral("/takes/\u8d70.bvh");
        h.sourceSize = 99;
        h.sourceModifiedMs = 1700000000000;
        h.frameCount = 600;
        h.frameTime = 1.0 / 120;
        CacheHeaderIndex index;
        index.record(QStringLiteral("a.mcfc"), id, h);
        QVERIFY(index.isModified());
        CacheHeaderIndex loaded;
        QString why;
        QVERIFY2(loaded.loadBytes(index.toBytes(), &why), qPrintable(why));
        QVERIFY(!loaded.isModified());
        const FeatureCacheHeader *found = loaded.lookUp(QStringLiteral("a.mcfc"), id);
        QVERIFY(found);
        QVERIFY(*found == h);
        QVERIFY(!loaded.lookUp(QStringLiteral("b.mcfc"), id));
        // Replaced by another file (QSaveFile does that): another inode, so the entry is not used.
        QVERIFY(QFile::remove(file));
        const QString other = dir.filePath(QStringLiteral("b.mcfc"));
        QVERIFY(writeAll(other, "other"));
        QVERIFY(writeAll(file, "first"));
        CacheFileIdentity now;
        QVERIFY(cacheFileIdentity(file, now));
        QVERIFY(now != id);
        QVERIFY(!loaded.lookUp(QStringLiteral("a.mcfc"), now));
        CacheFileIdentity longer = id;
        ++longer.size;
        QVERIFY(!loaded.lookUp(QStringLiteral("a.mcfc"), longer));
        loaded.forget(QStringLiteral("a.mcfc"));
        QVERIFY(loaded.isModified());
        QCOMPARE(loaded.size(), 0);
        QVERIFY(!cacheFileIdentity(dir.path(), now)); // a folder
        QVERIFY(!cacheFileIdentity(dir.filePath(QStringLiteral("none")), now));
    }
};

QTEST_GUILESS_MAIN(TestCacheHeaderIndex)
#include "tst_cacheheaderindex.moc"
