// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A project of copied CMU takes on disk, for the tests of the feature cache, the lazy
// takes and what reads them (header-only).

#include "documenttesthelpers.h"
#include "filebytes.h"

#include "project/projectcache.h"
#include "io/featurecachefile.h"
#include "io/projectwriter.h"

#include <QFile>
#include <QStringList>
#include <QTemporaryDir>

#include <initializer_list>

namespace mocapcut::testing {

/** What makeTakeProject() writes besides the takes. */
struct TakeProjectSetup {
    /** The first take curated: confirmed cuts at 469, 1213 and 1921 with four labelled clips (13_29's ground truth). */
    bool curateFirst = false;
    /** The feature cache built (every take analysed once), as `project cache` does. */
    bool buildCache = false;
};

/**
 * dir/lib.mocapcut over copies of the named CMU takes of tests/data (copies, so a test may
 * touch, change and delete them; their paths go to *sources in order), detected with the
 * default parameters. qFatal()s when the data or the folder is unusable: every test using it
 * would fail for the same reason.
 */
inline QString makeTakeProject(const QTemporaryDir &dir, std::initializer_list<const char *> names, QStringList &sources,
                               TakeProjectSetup setup = {})
{
    std::vector<TakeData> takes;
    for (const char *name : names) {
        const QString copy = dir.filePath(QString::fromLatin1(name) + QStringLiteral(".bvh"));
        if (!QFile::copy(dataPath(QStringLiteral("cmu/bvh/%1.bvh").arg(QLatin1String(name))), copy))
            qFatal("cannot copy %s into %s", name, qPrintable(dir.path()));
        sources << copy;
        TakeData t;
        LoadError e;
        if (!loadNewTake(copy, t, e, true))
            qFatal("%s", qPrintable(e.toString()));
        takes.push_back(std::move(t));
    }
    if (setup.curateFirst && !takes.empty()) {
        TakeData &first = takes[0];
        first.cuts = CutList(first.cuts.frameCount());
        for (int f : {469, 1213, 1921}) {
            Cut c;
            c.frame = f;
            c.state = CutState::Confirmed;
            first.cuts.insert(c);
        }
        const QStringList labels{QStringLiteral("JumpJack"), QStringLiteral("Twist"), QStringLiteral("ArmCircle"), QStringLiteral("Squat")};
        for (int i = 0; i < labels.size(); ++i)
            first.cuts.setClipLabel(i, labels[i]);
    }
    ProjectContent content;
    for (const TakeData &t : takes)
        content.takes.push_back(&t);
    const QString path = dir.filePath(QStringLiteral("lib.mocapcut"));
    QString why;
    if (!ProjectWriter::writeFile(content, path, &why))
        qFatal("%s", qPrintable(why));
    if (setup.buildCache) {
        CachedProject cp;
        LoadError e;
        if (!loadCachedProject(path, {}, cp, e) || !cp.pending.empty())
            qFatal("cannot build the feature cache of %s: %s", qPrintable(path), qPrintable(e.toString()));
    }
    return path;
}

/** dir/lib.mocapcut over copies of 13_29 (curated, as TakeProjectSetup::curateFirst) and 14_20: the project the cache tests open, damage and open again. */
inline QString makeCuratedPairProject(const QTemporaryDir &dir, QStringList &sources)
{
    TakeProjectSetup setup;
    setup.curateFirst = true;
    return makeTakeProject(dir, {"13_29", "14_20"}, sources, setup);
}

/**
 * The curated pair project (makeCuratedPairProject()) in a folder of its own, opened once with
 * loadCachedProject(): its caches, header index and source index are on disk. qFatal()s when
 * that fails, as makeTakeProject() does.
 */
struct CachedPairProject {
    QTemporaryDir dir;
    QStringList sources; ///< the copied takes, in the project's order
    QString path;        ///< the project file
    CachedProject cached; ///< what the first open gave
    LoadError error;     ///< for the test's own opens
    CachedPairProject() : path(makeCuratedPairProject(dir, sources))
    {
        if (!loadCachedProject(path, {}, cached, error))
            qFatal("cannot open %s from its caches: %s", qPrintable(path), qPrintable(error.toString()));
    }
};

/** A header as a feature cache holds it, with a value in every field. */
inline FeatureCacheHeader sampleCacheHeader()
{
    FeatureCacheHeader h;
    h.sourceSha256 = QByteArray(64, 'a');
    h.boneMapKey = QByteArrayLiteral("auto");
    h.sourcePath = QStringLiteral("/takes/walk.bvh");
    h.sourceSize = 12345;
    h.sourceModifiedMs = 1700000000000;
    h.frameCount = 3;
    h.frameTime = 1.0 / 120;
    return h;
}

/** Options for openCachedProject() whose log keeps the notes an open writes (a damaged cache or index is one). */
struct NoteLog {
    QStringList notes;
    ProjectCacheOptions options;
    NoteLog()
    {
        options.log = [this](const QString &n) { notes << n; };
    }
    NoteLog(const NoteLog &) = delete;
    NoteLog &operator=(const NoteLog &) = delete;
};

/**
 * The first offset of bytes (an index file) at which one flipped bit is read back by
 * Index::loadBytes() as good or leaves entries behind; -1 when every damaged copy is refused
 * and leaves the index empty, as the checksum (or the magic) must.
 */
template <typename Index>
qsizetype firstUncaughtFlip(const QByteArray &bytes)
{
    for (qsizetype at = 0; at < bytes.size(); ++at) {
        QByteArray damaged = bytes;
        damaged[at] = char(damaged[at] ^ 0x04);
        Index index;
        QString why;
        if (index.loadBytes(damaged, &why) || index.size() != 0)
            return at;
    }
    return -1;
}

} // namespace mocapcut::testing
