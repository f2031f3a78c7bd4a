// SPDX-License-Identifier: GPL-3.0-or-later
// Clips across the library: a project of three CMU takes curated from their ground truth
// (`project import-truth`). `project clips --label JumpJack` lists exactly the JumpJack clips
// `project show` lists, ignoring case, with take, frames, length and loop; without --label
// every labelled clip. The same query in-process (findLibraryClips) agrees, and exporting a
// selection (exportLibraryClips, `export --label`) writes just those clips with their take's
// numbering, an excluded one too when it was selected, and the manifest says so.
#include "clirunner.h"
#include "documenttesthelpers.h"

#include "project/libraryclips.h"
#include "document/project.h"
#include "project/projectexport.h"
#include "io/clipexporter.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <set>
#include <tuple>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

using ClipKey = std::tuple<QString, int, int, int>; // take, 1-based clip, start, end

/** The clips `project show` lists with label (case ignored; every labelled clip when empty). */
std::set<ClipKey> shownClips(const QString &project, const QString &label)
{
    const CliRun r = runCli({QStringLiteral("project"), QStringLiteral("show"), project});
    std::set<ClipKey> out;
    for (const QJsonValue &t : QJsonDocument::fromJson(r.out).object().value(QStringLiteral("takes")).toArray()) {
        const QString take = t.toObject().value(QStringLiteral("name")).toString();
        for (const QJsonValue &c : t.toObject().value(QStringLiteral("clips")).toArray()) {
            const QJsonObject o = c.toObject();
            const QString l = o.value(QStringLiteral("label")).toString();
            if (!l.isEmpty() && (label.isEmpty() || l.compare(label, Qt::CaseInsensitive) == 0))
                out.insert({take, o.value(QStringLiteral("index")).toInt(), o.value(QStringLiteral("start")).toInt(),
                            o.value(QStringLiteral("end")).toInt()});
        }
    }
    return out;
}

QJsonObject clipsJson(const QString &project, const QStringList &extra)
{
    const CliRun r = runCli(QStringList{QStringLiteral("project"), QStringLiteral("clips"), project, QStringLiteral("--json")} + extra);
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

std::set<ClipKey> keysOf(const QJsonObject &listing)
{
    std::set<ClipKey> out;
    for (const QJsonValue &c : listing.value(QStringLiteral("clips")).toArray()) {
        const QJsonObject o = c.toObject();
        out.insert({o.value(QStringLiteral("take")).toString(), o.value(QStringLiteral("clip")).toInt(),
                    o.value(QStringLiteral("start")).toInt(), o.value(QStringLiteral("end")).toInt()});
    }
    return out;
}

/** Segments of the ground truth files labelled label (what import-truth made clips of). */
int truthSegments(const QString &label)
{
    int n = 0;
    for (const char *take : {"13_29", "13_30", "14_14"}) {
        QFile f(dataPath(QStringLiteral("groundtruth/%1.json").arg(QLatin1String(take))));
        f.open(QIODevice::ReadOnly);
        for (const QJsonValue &s : QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("segments")).toArray())
            n += s.toObject().value(QStringLiteral("label")).toString() == label ? 1 : 0;
    }
    return n;
}

} // namespace

class TestLibraryClips : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
        QVERIFY(mDir.isValid());
        mProject = mDir.filePath(QStringLiteral("library.mocapcut"));
        QStringList takes;
        for (const char *t : {"13_29", "13_30", "14_14"})
            takes << dataPath(QStringLiteral("cmu/bvh/%1.bvh").arg(QLatin1String(t)));
        QVERIFY(makeCliProject(mProject, takes));
        const CliRun imported = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), mProject, QStringLiteral("--gt-dir"),
                                        dataPath(QStringLiteral("groundtruth"))});
        QVERIFY2(imported.exitCode == 0, imported.err.constData());
    }

    void cliListsTheClipsOfALabel()
    {
        const QJsonObject listing = clipsJson(mProject, {QStringLiteral("--label"), QStringLiteral("JumpJack")});
        const std::set<ClipKey> expected = shownClips(mProject, QStringLiteral("JumpJack"));
        QCOMPARE(int(expected.size()), truthSegments(QStringLiteral("JumpJack")));
        QVERIFY(expected.size() >= 3);
        QCOMPARE(keysOf(listing), expected);
        QCOMPARE(listing.value(QStringLiteral("count")).toInt(), int(expected.size()));
        QCOMPARE(listing.value(QStringLiteral("label")).toString(), QStringLiteral("JumpJack"));
        std::set<QString> takes;
        for (const QJsonValue &c : listing.value(QStringLiteral("clips")).toArray()) {
            const QJsonObject o = c.toObject();
            takes.insert(o.value(QStringLiteral("take")).toString());
            QCOMPARE(o.value(QStringLiteral("label")).toString(), QStringLiteral("JumpJack"));
            const int frames = o.value(QStringLiteral("end")).toInt() - o.value(QStringLiteral("start")).toInt() + 1;
            QCOMPARE(o.value(QStringLiteral("frames")).toInt(), frames);
            QVERIFY(std::abs(o.value(QStringLiteral("seconds")).toDouble() - frames / 120.0) < 1e-3); // all three at 120 fps
            QVERIFY(o.value(QStringLiteral("loop")).isNull());
            QCOMPARE(o.value(QStringLiteral("excluded")).toBool(), false);
        }
        QCOMPARE(int(takes.size()), 3); // every take jumps

        // Case is ignored; without --label every labelled clip; an unknown label finds none.
        QCOMPARE(keysOf(clipsJson(mProject, {QStringLiteral("--label"), QStringLiteral("jumpjack")})), expected);
        const std::set<ClipKey> all = shownClips(mProject, QString());
        QCOMPARE(keysOf(clipsJson(mProject, {})), all);
        QVERIFY(all.size() > expected.size());
        QCOMPARE(clipsJson(mProject, {QStringLiteral("--label"), QStringLiteral("Moonwalk")}).value(QStringLiteral("count")).toInt(), 0);

        // The table: a header and the count in words.
        const CliRun text = runCli({QStringLiteral("project"), QStringLiteral("clips"), mProject, QStringLiteral("--label"), QStringLiteral("JumpJack")});
        QCOMPARE(text.exitCode, 0);
        const QString out = QString::fromUtf8(text.out);
        QVERIFY2(out.startsWith(QStringLiteral("take")), qPrintable(out));
        QVERIFY2(out.contains(QStringLiteral("%1 clips labelled \u201cJumpJack\u201d in 3 takes").arg(expected.size())), qPrintable(out));
        // A TAKE argument is a usage error.
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("clips"), mProject, QStringLiteral("13_29")}).exitCode, 1);
    }

    void exportWritesJustTheLabelsClips()
    {
        const QString out = mDir.filePath(QStringLiteral("jumpjacks"));
        const CliRun r = runCli({QStringLiteral("export"), mProject, QStringLiteral("--label"), QStringLiteral("jumpjack"), QStringLiteral("--out"), out,
                                 QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const std::set<ClipKey> expected = shownClips(mProject, QStringLiteral("JumpJack"));
        QList<ExportedClip> written;
        QVERIFY(ClipExporter::readManifest(out, written));
        std::set<ClipKey> got;
        for (const ExportedClip &c : std::as_const(written)) {
            QCOMPARE(c.label, QStringLiteral("JumpJack"));
            QVERIFY(QFileInfo::exists(QDir(out).filePath(c.file)));
            got.insert({c.take, c.clipIndex, c.start, c.end});
        }
        QCOMPARE(got, expected);
        QCOMPARE(QDir(out).entryList({QStringLiteral("*.bvh")}).size(), int(expected.size()));
        // No such label: refused, nothing written.
        const QString none = mDir.filePath(QStringLiteral("none"));
        QCOMPARE(runCli({QStringLiteral("export"), mProject, QStringLiteral("--label"), QStringLiteral("Moonwalk"), QStringLiteral("--out"), none}).exitCode, 1);
        QVERIFY(!QFileInfo::exists(none));
    }

    /** In-process: the query agrees with the CLI; a selection with an excluded clip exports it; a loop is listed and written as its loop. */
    void selectionExportsWhatWasSelected()
    {
        Project project;
        LoadedProject loaded;
        LoadError error;
        QVERIFY2(loadProject(mProject, loaded, error), qPrintable(error.toString()));
        applyLoadedProject(project, std::move(loaded));
        std::vector<LibraryClip> twists = findLibraryClips(project, QStringLiteral("twist"));
        QVERIFY(twists.size() >= 3);
        std::set<ClipKey> keys;
        for (const LibraryClip &c : twists) {
            keys.insert({c.takeName, c.clip + 1, c.first, c.last});
            QCOMPARE(project.take(c.take)->clip(c.clip).label, QStringLiteral("Twist"));
            QVERIFY(std::abs(c.seconds() - c.frameCount() / 120.0) < 1e-3); // the BVH says 0.008333
        }
        QCOMPARE(keys, shownClips(mProject, QStringLiteral("Twist")));

        // The first Twist excluded from export, the second made a loop; select those two.
        MotionDocument *first = project.take(twists[0].take);
        QVERIFY(first->setClipExcluded(twists[0].clip, true).ok());
        MotionDocument *second = project.take(twists[1].take);
        const LoopRange loop{twists[1].first + 10, twists[1].first + 130, 0};
        QVERIFY(second->setClipLoop(twists[1].clip, loop).ok());
        twists = findLibraryClips(project, QStringLiteral("Twist"));
        QVERIFY(twists[0].excluded);
        QCOMPARE(twists[1].loop, loop);
        const std::vector<LibraryClip> selection{twists[0], twists[1]};
        const QString out = mDir.filePath(QStringLiteral("selection"));
        const ExportResult result = exportLibraryClips(project, selection, out);
        QVERIFY2(result.ok(), qPrintable(result.error));
        QCOMPARE(result.clips.size(), 2);
        QCOMPARE(result.clips[0].take, twists[0].takeName);
        QCOMPARE(result.clips[0].clipIndex, twists[0].clip + 1);
        QCOMPARE(result.clips[0].start, twists[0].first);
        QCOMPARE(result.clips[0].end, twists[0].last);
        QVERIFY(result.clips[1].loop);
        QCOMPARE(result.clips[1].start, loop.first);
        QCOMPARE(result.clips[1].end, loop.last);
        // The take's own export flags are untouched by the selection.
        QVERIFY(first->clip(twists[0].clip).excluded);
        QCOMPARE(first->undoStack()->count(), 1);
        // Nothing selected: nothing written.
        QVERIFY(exportLibraryClips(project, {}, mDir.filePath(QStringLiteral("empty"))).clips.isEmpty());
        QVERIFY(!QFileInfo::exists(mDir.filePath(QStringLiteral("empty"))));
    }

private:
    QTemporaryDir mDir;
    QString mProject;
};

QTEST_GUILESS_MAIN(TestLibraryClips)
#include "tst_libraryclips.moc"
