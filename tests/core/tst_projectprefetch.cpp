// SPDX-License-Identifier: GPL-3.0-or-later
// A project read ahead on its own thread (project/projectprefetch.h, the editor's command
// line): it gives what openCachedProject() gives, with the notes it logged, once; it is the
// read of an open only for the same file and cache location; a broken file fails the same way.
#include "cachedprojecthelpers.h"

#include "project/projectcache.h"
#include "project/projectprefetch.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

class TestProjectPrefetch : public QObject {
    Q_OBJECT
private slots:
    void givesWhatAnOpenReads()
    {
        QTemporaryDir dir;
        QStringList sources;
        TakeProjectSetup setup;
        setup.curateFirst = true;
        const QString path = makeTakeProject(dir, {"13_29", "14_20"}, sources, setup);
        CachedProject built;
        LoadError e;
        QVERIFY(loadCachedProject(path, {}, built, e));
        // Without the header index the open reads the headers from the files and notes nothing;
        // a damaged one is a note: the prefetch hands it over.
        QFile index(headerIndexPath(built.cacheDir));
        QVERIFY(index.open(QIODevice::WriteOnly | QIODevice::Truncate));
        index.write("not an index");
        index.close();
        QStringList directNotes;
        ProjectCacheOptions logging;
        logging.log = [&](const QString &n) { directNotes << n; };
        CachedProject direct;
        QVERIFY(openCachedProject(path, logging, direct, e));
        QVERIFY(!directNotes.isEmpty());
        QVERIFY(index.open(QIODevice::WriteOnly | QIODevice::Truncate));
        index.write("not an index");
        index.close();

        ProjectPrefetch prefetch(path, {});
        QCOMPARE(prefetch.path(), QFileInfo(path).absoluteFilePath());
        QVERIFY(prefetch.matches(QFileInfo(path).absoluteFilePath(), CacheLocation::BesideProject));
        QVERIFY(!prefetch.matches(QFileInfo(path).absoluteFilePath(), CacheLocation::UserCache));
        QVERIFY(!prefetch.matches(dir.filePath(QStringLiteral("other.mocapcut")), CacheLocation::BesideProject));
        CachedProject ahead;
        LoadError error;
        QStringList notes;
        QVERIFY(prefetch.take(ahead, error, notes));
        QVERIFY(!error.isError());
        QCOMPARE(notes, directNotes);
        QCOMPARE(ahead.cacheFiles, direct.cacheFiles);
        QCOMPARE(ahead.cacheDir, direct.cacheDir);
        QCOMPARE(ahead.pending, direct.pending);
        QCOMPARE(ahead.loaded.path, direct.loaded.path);
        QCOMPARE(ahead.loaded.data.takes.size(), size_t(2));
        for (size_t i = 0; i < 2; ++i) {
            QCOMPARE(ahead.loaded.data.takes[i].name, direct.loaded.data.takes[i].name);
            QVERIFY(ahead.loaded.data.takes[i].cuts == direct.loaded.data.takes[i].cuts);
            QCOMPARE(ahead.loaded.data.takes[i].frameTime, direct.loaded.data.takes[i].frameTime);
        }
        QVERIFY(!ahead.options.log); // no reference to the prefetch is left behind

        // Once: it no longer matches, and a second take says why instead of giving a copy.
        QVERIFY(!prefetch.matches(QFileInfo(path).absoluteFilePath(), CacheLocation::BesideProject));
        CachedProject again;
        QVERIFY(!prefetch.take(again, error, notes));
        QVERIFY(!error.message.isEmpty());
        QVERIFY(again.loaded.data.takes.empty());
    }

    void brokenFileFailsAsAnOpen()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.mocapcut"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"mocapcut-project\", \"formatVersion\": 6, \"takes\": [");
        f.close();
        CachedProject direct;
        LoadError directError;
        QVERIFY(!openCachedProject(path, {}, direct, directError));
        ProjectPrefetch prefetch(path, {});
        CachedProject ahead;
        LoadError error;
        QStringList notes;
        QVERIFY(!prefetch.take(ahead, error, notes));
        QCOMPARE(error.toString(), directError.toString());
    }

    void unusedPrefetchIsWaitedFor()
    {
        QTemporaryDir dir;
        QStringList sources;
        const QString path = makeTakeProject(dir, {"13_29"}, sources, {});
        // Destroyed without being taken (the open asked for another file): it waits for its read.
        { ProjectPrefetch prefetch(path, {}); }
        QVERIFY(QFile::exists(path));
    }
};

QTEST_GUILESS_MAIN(TestProjectPrefetch)
#include "tst_projectprefetch.moc"
