// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A project of copied CMU takes on disk, for the tests of the feature cache, the lazy
// takes and what reads them (header-only).

#include "documenttesthelpers.h"

#include "project/projectcache.h"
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

} // namespace mocapcut::testing
