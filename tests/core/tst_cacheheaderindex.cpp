// SPDX-License-Identifier: GPL-3.0-or-later
// The cache folder's header index (headers.index): opening a project reads its takes' cache
// headers from it while each cache file is the one indexed, and falls back to the files'
// own headers when the index is missing, stale (a cache rewritten, restamped or replaced)
// or damaged, giving the same project as without it.
#include "cachedprojecthelpers.h"

#include "io/cacheheaderindex.h"
#include "io/sourceindex.h"
#include "project/projectcache.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <vector>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** Where each key stands in an index file's bytes (QDataStream writes a QString as UTF-16), -1 when it is not there. */
std::vector<qsizetype> keyOffsets(const QByteArray &bytes, const QStringList &keys)
{
    std::vector<qsizetype> at;
    for (const QString &key : keys) {
        QByteArray utf16;
        for (const QChar c : key) {
            utf16 += char(c.unicode() & 0xff); // little-endian, as the index files are
            utf16 += char(c.unicode() >> 8);
        }
        at.push_back(bytes.indexOf(utf16));
    }
    return at;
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
        CachedPairProject project;
        const QString indexFile = headerIndexPath(project.cached.cacheDir);
        // Written with the caches: the next open reads no cache file's header.
        QVERIFY(QFile::exists(indexFile));
        CachedProject first;
        QVERIFY(openCachedProject(project.path, {}, first, project.error));
        QCOMPARE(first.headersRead, 0);
        QVERIFY(first.pending.empty());

        // Without the index every header is read from its file, and the index is written again.
        QVERIFY(QFile::remove(indexFile));
        NoteLog log;
        CachedProject withoutIndex;
        QVERIFY(openCachedProject(project.path, log.options, withoutIndex, project.error));
        QCOMPARE(withoutIndex.headersRead, 2);
        QVERIFY(log.notes.isEmpty()); // a missing index is not worth a note
        compareOpens(withoutIndex, first);
        QVERIFY(QFile::exists(indexFile));
        CachedProject again;
        QVERIFY(openCachedProject(project.path, {}, again, project.error));
        QCOMPARE(again.headersRead, 0);
        compareOpens(again, first);

        // A deleted cache file's entry goes with it: the rebuilt file is read once, then indexed.
        CacheHeaderIndex before;
        QVERIFY(before.load(indexFile));
        QCOMPARE(before.size(), 2);
        QVERIFY(QFile::remove(first.cacheFiles[0]));
        CachedProject deleted;
        QVERIFY(openCachedProject(project.path, {}, deleted, project.error));
        QCOMPARE(deleted.pending, std::vector<int>{0});
        CacheHeaderIndex after;
        QVERIFY(after.load(indexFile));
        QCOMPARE(after.size(), 1);
        QCOMPARE(analyseCachedTakes(deleted), 1);
        CachedProject rebuilt;
        QVERIFY(openCachedProject(project.path, {}, rebuilt, project.error));
        QCOMPARE(rebuilt.headersRead, 0);
        compareOpens(rebuilt, first);
    }

    void staleEntryFallsBackToTheFile()
    {
        CachedPairProject project;
        const QString file = project.cached.cacheFiles[1];
        const QByteArray good = fileBytes(file);

        // A foreign file under the cache's name: the indexed header is not used, the take is rebuilt.
        QVERIFY(writeFileBytes(file, fileBytes(project.sources[1]).left(4096)));
        NoteLog log;
        CachedProject foreign;
        QVERIFY(openCachedProject(project.path, log.options, foreign, project.error));
        QCOMPARE(foreign.pending, std::vector<int>{1});
        QVERIFY(foreign.cacheFiles[1].isEmpty());
        QCOMPARE(log.notes.size(), 1);
        QVERIFY2(log.notes[0].contains(QLatin1String("rebuilt")), qPrintable(log.notes[0]));
        QCOMPARE(analyseCachedTakes(foreign), 1);

        // The rebuilt cache is indexed when it is written: the next open reads no header.
        CachedProject rebuilt;
        QVERIFY(openCachedProject(project.path, {}, rebuilt, project.error));
        QCOMPARE(rebuilt.headersRead, 0);
        QVERIFY(rebuilt.pending.empty());
        QCOMPARE(rebuilt.cacheFiles[1], file);

        // The cache file of another source (same size, new inode and time) under this take's
        // name: its own header is read, which names another source, so the take is rebuilt.
        const QString other = project.cached.cacheFiles[0];
        QVERIFY(QFile::remove(file));
        QVERIFY(QFile::copy(other, file));
        log.notes.clear();
        CachedProject swapped;
        QVERIFY(openCachedProject(project.path, log.options, swapped, project.error));
        QCOMPARE(swapped.pending, std::vector<int>{1});
        QCOMPARE(swapped.headersRead, 0); // nothing good read from a file
        QCOMPARE(log.notes.size(), 1);
        QVERIFY2(log.notes[0].contains(QLatin1String("another source")), qPrintable(log.notes[0]));

        // The original bytes back as a new file: read from the file once, then from the index.
        QVERIFY(QFile::remove(file));
        QVERIFY(writeFileBytes(file, good));
        CachedProject restored;
        QVERIFY(openCachedProject(project.path, {}, restored, project.error));
        QCOMPARE(restored.headersRead, 1);
        QVERIFY(restored.pending.empty());
        CachedProject next;
        QVERIFY(openCachedProject(project.path, {}, next, project.error));
        QCOMPARE(next.headersRead, 0);
        compareOpens(next, restored);
    }

    void damagedIndexIsIgnored()
    {
        CachedPairProject project;
        CachedProject reference;
        QVERIFY(openCachedProject(project.path, {}, reference, project.error));
        QCOMPARE(reference.headersRead, 0);
        const QString indexFile = headerIndexPath(project.cached.cacheDir);
        QByteArray bytes = fileBytes(indexFile);
        CacheHeaderIndex index;
        QString why;
        QVERIFY2(index.loadBytes(bytes, &why), qPrintable(why));
        QCOMPARE(index.size(), 2);
        // Every flipped byte is caught by the checksum (or the magic); a truncated file too.
        QCOMPARE(firstUncaughtFlip<CacheHeaderIndex>(bytes), qsizetype(-1));
        CacheHeaderIndex truncated;
        QVERIFY(!truncated.loadBytes(bytes.left(bytes.size() - 1), &why));
        QCOMPARE(truncated.size(), 0);

        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x04);
        QVERIFY(writeFileBytes(indexFile, bytes));
        NoteLog log;
        CachedProject damaged;
        QVERIFY(openCachedProject(project.path, log.options, damaged, project.error));
        QCOMPARE(damaged.headersRead, 2);
        compareOpens(damaged, reference);
        QCOMPARE(log.notes.size(), 1);
        QVERIFY2(log.notes[0].contains(QLatin1String("cache header index")), qPrintable(log.notes[0]));
        // ... and the rewritten index serves the next open.
        CachedProject third;
        QVERIFY(openCachedProject(project.path, {}, third, project.error));
        QCOMPARE(third.headersRead, 0);
        compareOpens(third, reference);

        // Not a regular file (a folder under its name): ignored with a note, the headers read from the files.
        QVERIFY(QFile::remove(indexFile));
        QVERIFY(QDir().mkpath(indexFile));
        log.notes.clear();
        CachedProject folder;
        QVERIFY(openCachedProject(project.path, log.options, folder, project.error));
        QCOMPARE(folder.headersRead, 2);
        compareOpens(folder, reference);
        QVERIFY(!log.notes.isEmpty());
    }

    /** The same entries give the same bytes, whatever order they were recorded in: sorted by key. */
    void indexesWriteTheirEntriesSortedByKey()
    {
        QStringList names;
        for (int i = 0; i < 300; ++i)
            names << QStringLiteral("%1.mcfc").arg(QString::number(i * 7919 % 1000, 16).rightJustified(4, u'0'));
        QStringList sorted = names;
        std::sort(sorted.begin(), sorted.end());
        CacheHeaderIndex forwards, backwards;
        SourceIndex sourcesForwards, sourcesBackwards;
        for (qsizetype i = 0; i < names.size(); ++i) {
            FeatureCacheHeader h;
            h.sourceSha256 = QByteArray(64, 'a' + char(i % 6));
            h.frameCount = int(i);
            FileIdentity id{100 + i, 1700000000000000000 + i, 1, quint64(i)};
            forwards.record(names[i], id, h);
            sourcesForwards.record(QStringLiteral("/takes/") + names[i], id.size, i, h.sourceSha256);
            const qsizetype j = names.size() - 1 - i;
            h.sourceSha256 = QByteArray(64, 'a' + char(j % 6));
            h.frameCount = int(j);
            id = FileIdentity{100 + j, 1700000000000000000 + j, 1, quint64(j)};
            backwards.record(names[j], id, h);
            sourcesBackwards.record(QStringLiteral("/takes/") + names[j], id.size, j, h.sourceSha256);
        }
        const QByteArray bytes = forwards.toBytes();
        QCOMPARE(backwards.toBytes(), bytes);
        QCOMPARE(sourcesBackwards.toBytes(), sourcesForwards.toBytes());
        const std::vector<qsizetype> at = keyOffsets(bytes, sorted);
        QVERIFY(at.front() > 0);
        QVERIFY(std::is_sorted(at.begin(), at.end()));
        // Read back and written again: the same bytes, so an unchanged index is rewritten identically.
        CacheHeaderIndex loaded;
        QString why;
        QVERIFY2(loaded.loadBytes(bytes, &why), qPrintable(why));
        QCOMPARE(loaded.size(), int(names.size()));
        QCOMPARE(loaded.toBytes(), bytes);
    }

    void entryIsUsedOnlyForTheIndexedFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("a.mcfc"));
        QVERIFY(writeFileBytes(file, "first"));
        FileIdentity id;
        QVERIFY(regularFileIdentity(file, id));
        QCOMPARE(id.size, qint64(5));
        FeatureCacheHeader h = sampleCacheHeader();
        h.sourcePath = QStringLiteral("/takes/\u8d70.bvh"); // a path beyond Latin-1 survives the index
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
        QVERIFY(writeFileBytes(other, "other"));
        QVERIFY(writeFileBytes(file, "first"));
        FileIdentity now;
        QVERIFY(regularFileIdentity(file, now));
        QVERIFY(now != id);
        QVERIFY(!loaded.lookUp(QStringLiteral("a.mcfc"), now));
        FileIdentity longer = id;
        ++longer.size;
        QVERIFY(!loaded.lookUp(QStringLiteral("a.mcfc"), longer));
        loaded.forget(QStringLiteral("a.mcfc"));
        QVERIFY(loaded.isModified());
        QCOMPARE(loaded.size(), 0);
        QVERIFY(!regularFileIdentity(dir.path(), now)); // a folder
        QVERIFY(!regularFileIdentity(dir.filePath(QStringLiteral("none")), now));
    }
};

QTEST_GUILESS_MAIN(TestCacheHeaderIndex)
#include "tst_cacheheaderindex.moc"
