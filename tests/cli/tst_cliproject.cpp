// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: mocapcut-cli project new|add|detect|show and export.
#include "clirunner.h"
#include "documenttesthelpers.h"
#include "io/takereader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/**
 * dir/lib.mocapcut holding a copy of 13_29 named walk.bvh (and the extra takes), then the copy
 * removed: a take whose source file is missing. Empty when a step failed.
 */
QString projectWithMissingWalk(const QTemporaryDir &dir, const QStringList &extra = {})
{
    const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
    const QString walk = dir.filePath(QStringLiteral("walk.bvh"));
    if (!QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), walk) || runCli({"project", "new", p}).exitCode != 0
        || runCli(QStringList{"project", "add", p, walk} + extra).exitCode != 0 || !QFile::remove(walk))
        return {};
    return p;
}

} // namespace

class TestCliProject : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    void projectWorkflow()
    {
        QTemporaryDir tmp;
        const QString p = tmp.filePath(QStringLiteral("lib.mocapcut"));
        const QString a = dataPath(QStringLiteral("cmu/bvh/13_29.bvh"));
        const QString b = dataPath(QStringLiteral("cmu/bvh/14_14.bvh"));
        CliRun r = runCli({"project", "new", p});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFile::exists(p));
        r = runCli({"project", "new", p});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("use --force"));
        QCOMPARE(runCli({"project", "new", p, "--force"}).exitCode, 0);

        r = runCli({"project", "add", p, a, b, "--no-detect"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = runCli({"project", "add", p, a});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.contains("already in the project"));

        r = runCli({"project", "show", p});
        QCOMPARE(r.exitCode, 0);
        QJsonObject show = QJsonDocument::fromJson(r.out).object();
        QJsonArray takes = show.value(QStringLiteral("takes")).toArray();
        QCOMPARE(takes.size(), 2);
        QCOMPARE(takes[0].toObject().value(QStringLiteral("cuts")).toArray().size(), 0);
        QCOMPARE(takes[0].toObject().value(QStringLiteral("frames")).toInt(), 4593);
        QCOMPARE(takes[0].toObject().value(QStringLiteral("source")).toObject().value(QStringLiteral("state")).toString(), QStringLiteral("ok"));

        r = runCli({"project", "detect", p, "--take", "14_14", "--param", "0.4", "--cutoff", "1.5"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        show = QJsonDocument::fromJson(runCli({"project", "show", p}).out).object();
        takes = show.value(QStringLiteral("takes")).toArray();
        QCOMPARE(takes[0].toObject().value(QStringLiteral("cuts")).toArray().size(), 0);  // not selected
        const QJsonObject t1 = takes[1].toObject();
        const int cuts = t1.value(QStringLiteral("cuts")).toArray().size();
        QVERIFY(cuts > 0);
        QCOMPARE(t1.value(QStringLiteral("clips")).toArray().size(), cuts + 1);
        QCOMPARE(t1.value(QStringLiteral("detection")).toObject().value(QStringLiteral("param")).toDouble(), 0.4);
        QCOMPARE(t1.value(QStringLiteral("detection")).toObject().value(QStringLiteral("cutoffHz")).toDouble(), 1.5);
        // the CLI's result matches the core detector on the same take (a take added to a project
        // without curated takes gets the change points, as in the editor)
        QCOMPARE(t1.value(QStringLiteral("detection")).toObject().value(QStringLiteral("method")).toString(), QStringLiteral("changepoint"));
        {
            TakeData d;
            LoadError error;
            DetectionParams params;
            params.method = QStringLiteral("changepoint"); // the CLI's default
            params.param = 0.4;
            params.cutoffHz = 1.5;
            QVERIFY(loadNewTake(b, d, error, true, {}, params));
            QCOMPARE(d.cuts.cutCount(), cuts);
            QCOMPARE(t1.value(QStringLiteral("cuts")).toArray()[0].toObject().value(QStringLiteral("frame")).toInt(), d.cuts.cut(0).frame);
        }

        // export the project
        const QString out = tmp.filePath(QStringLiteral("out"));
        r = runCli({"export", p, "--out", out, "--template", "{take}-{index:03}"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray manifest = QJsonDocument::fromJson(fileBytes(out + QStringLiteral("/manifest.json"))).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(manifest.size(), 1 + cuts + 1);
        QVERIFY(QFile::exists(out + QStringLiteral("/13_29-001.bvh")));
        QVERIFY(QFile::exists(out + QStringLiteral("/14_14-002.bvh")));
        QVERIFY(QFile::exists(out + QStringLiteral("/manifest.csv")));
        // again into the same folder: refused unless --overwrite, nothing written
        QFile::resize(out + QStringLiteral("/13_29-001.bvh"), 5);
        r = runCli({"export", p, "--out", out, "--template", "{take}-{index:03}"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("13_29-001.bvh") && r.err.contains("--overwrite"), r.err.constData());
        QCOMPARE(QFileInfo(out + QStringLiteral("/13_29-001.bvh")).size(), 5);
        r = runCli({"export", p, "--out", out, "--template", "{take}-{index:03}", "--overwrite"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFileInfo(out + QStringLiteral("/13_29-001.bvh")).size() > 5);
        // one take at a time into one folder: the manifest keeps the other take's entries
        const QString perTake = tmp.filePath(QStringLiteral("per-take"));
        QCOMPARE(runCli({"export", p, "--out", perTake, "--take", "13_29"}).exitCode, 0);
        QCOMPARE(runCli({"export", p, "--out", perTake, "--take", "14_14"}).exitCode, 0);
        const QJsonArray merged = QJsonDocument::fromJson(fileBytes(perTake + QStringLiteral("/manifest.json"))).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(merged.size(), 1 + cuts + 1);
        QCOMPARE(merged.first().toObject().value(QStringLiteral("take")).toString(), QStringLiteral("13_29"));

        // errors
        QCOMPARE(runCli({"project", "frobnicate", p}).exitCode, 1);
        QCOMPARE(runCli({"project", "show"}).exitCode, 1);
        r = runCli({"project", "detect", p, "--take", "nope"}); // the project decides: exit 2, as loop and export
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the project has no take 'nope'"), r.err.constData());
        QCOMPARE(runCli({"export", p, "--out", tmp.filePath(QStringLiteral("nope")), "--take", "nope"}).exitCode, 2);
        QCOMPARE(runCli({"project", "detect", p, "--param", "3"}).exitCode, 1);
        r = runCli({"project", "show", tmp.filePath(QStringLiteral("missing.mocapcut"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("does not exist"));
        r = runCli({"project", "add", p, tmp.filePath(QStringLiteral("nope.bvh"))});
        QCOMPARE(r.exitCode, 2);
    }

    /**
     * A take whose source is missing: each verb warns once, hints once what to do from a shell
     * (not the editor's "Use Locate…" alone), and its own error does not repeat the warning.
     */
    void aMissingSourceIsSaidOnce()
    {
        QTemporaryDir tmp;
        const QString p = projectWithMissingWalk(tmp);
        QVERIFY(!p.isEmpty());
        QDir(p + QStringLiteral("-cache")).removeRecursively();
        const QList<QStringList> verbs{{"project", "show", p},
                                       {"project", "detect", p},
                                       {"loop", p, "--take", "walk", "--clip", "1"},
                                       {"export", p, "--out", tmp.filePath(QStringLiteral("out"))}};
        for (const QStringList &verb : verbs) {
            const CliRun r = runCli(verb);
            const QByteArray what = verb.join(QLatin1Char(' ')).toUtf8() + ":\n" + r.err;
            QCOMPARE(r.err.count("was not found"), 1);
            QVERIFY2(r.err.count("hint: ") == 1 && r.err.contains("move the missing file back"), what.constData());
            QVERIFY2(!r.err.contains("Use Locate"), what.constData());
        }
        QCOMPARE(runCli({"loop", p, "--take", "walk", "--clip", "1"}).err.count("walk: skipped: its source file is missing"), 1);
    }

    /**
     * One take's file missing in a library does not hold back the export of the others: they
     * are written, the missing one is named on stderr and the exit code (2) says the export is
     * incomplete; with every take missing nothing is written (the verbs above).
     */
    void exportLeavesOutATakeWhoseSourceIsMissing()
    {
        QTemporaryDir tmp;
        const QString p = projectWithMissingWalk(tmp, {dataPath(QStringLiteral("cmu/bvh/14_14.bvh"))});
        QVERIFY(!p.isEmpty());
        const QString out = tmp.filePath(QStringLiteral("out"));
        const CliRun r = runCli({"export", p, "--out", out, "--template", "{take}-{index:03}"});
        QVERIFY2(r.exitCode == 2, r.err.constData());
        QVERIFY2(r.err.contains("warning: the source file of 1 take is missing, its clips were not exported: walk ("), r.err.constData());
        const QStringList written = QDir(out).entryList({QStringLiteral("*.bvh")}, QDir::Files);
        QVERIFY(!written.isEmpty());
        for (const QString &f : written)
            QVERIFY2(f.startsWith(QLatin1String("14_14-")), qPrintable(f));
        QVERIFY2(r.out.contains(QByteArray::number(written.size()) + " clips written"), r.out.constData());
    }

    /**
     * A library is a folder of folders: `project add PROJECT FOLDER` adds every take below it
     * (BVH and ASF/AMC, subfolders included, in path order), as `detect FOLDER` reads them, and
     * a folder without a take is an error that says so instead of "unknown file type ''".
     */
    void addsEveryTakeBelowAFolder()
    {
        QTemporaryDir tmp;
        const QString lib = tmp.filePath(QStringLiteral("takes"));
        QVERIFY(QDir().mkpath(lib + QStringLiteral("/subject13")));
        QVERIFY(QDir().mkpath(lib + QStringLiteral("/subject02")));
        QVERIFY(QDir().mkpath(tmp.filePath(QStringLiteral("empty/notes"))));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), lib + QStringLiteral("/subject13/13_29.bvh")));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), lib + QStringLiteral("/subject13/13_30.BVH")));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02.asf")), lib + QStringLiteral("/subject02/02.asf")));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02_01.amc")), lib + QStringLiteral("/subject02/02_01.amc")));
        const QString p = tmp.filePath(QStringLiteral("lib.mocapcut"));
        QCOMPARE(runCli({"project", "new", p}).exitCode, 0);
        CliRun r = runCli({"project", "add", p, lib});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray takes = QJsonDocument::fromJson(runCli({"project", "show", p}).out).object().value(QStringLiteral("takes")).toArray();
        QStringList names;
        for (const QJsonValue &t : takes)
            names << t.toObject().value(QStringLiteral("name")).toString();
        QCOMPARE(names, QStringList({QStringLiteral("02_01"), QStringLiteral("13_29"), QStringLiteral("13_30")}));
        // Again, with one take more: only the new one is added, the others are counted as
        // skipped in one line (not a line per file of a library of hundreds).
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/bvh/14_14.bvh")), lib + QStringLiteral("/subject13/14_14.bvh")));
        r = runCli({"project", "add", p, lib});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("14_14: ") && !r.out.contains("13_29"), r.out.constData());
        QVERIFY2(r.err.contains("3 take files below the folders given already in the project, skipped")
                     && !r.err.contains("already in the project, skipped\n13"), r.err.constData());
        QCOMPARE(r.err.count("skipped"), 1);
        QCOMPARE(QJsonDocument::fromJson(runCli({"project", "show", p}).out).object().value(QStringLiteral("takes")).toArray().size(), 4);
        // A file named on its own is still named when skipped.
        r = runCli({"project", "add", p, lib + QStringLiteral("/subject13/13_29.bvh")});
        QVERIFY2(r.err.contains("13_29.bvh: already in the project, skipped"), r.err.constData());
        r = runCli({"project", "add", p, tmp.filePath(QStringLiteral("empty"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no take in this folder or below it") && !r.err.contains("unknown file type"), r.err.constData());
    }

    /**
     * Ground truth is matched to the takes by file name; a file that names no take (a typo, a
     * take not added yet) is said to be skipped, with its name, instead of passing unnoticed
     * among the ones that were imported.
     */
    void aTruthFileOfNoTakeIsNamed()
    {
        QTemporaryDir tmp;
        const QString p = tmp.filePath(QStringLiteral("lib.mocapcut"));
        const QString truth = tmp.filePath(QStringLiteral("truth"));
        QVERIFY(QDir().mkpath(truth));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/13_29.json")), truth + QStringLiteral("/13_29.json")));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/13_30.json")), truth + QStringLiteral("/13-30.json"))); // a typo
        QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/14_14.json")), truth + QStringLiteral("/14_14.json"))); // not added
        QCOMPARE(runCli({"project", "new", p}).exitCode, 0);
        QCOMPARE(runCli({"project", "add", p, dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), dataPath(QStringLiteral("cmu/bvh/13_30.bvh"))}).exitCode, 0);
        const CliRun r = runCli({"project", "import-truth", p, "--gt-dir", truth});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("13_29: 5 confirmed cuts"), r.out.constData());
        QVERIFY2(r.err.contains("note: 2 files in " + truth.toUtf8() + " match no take of the project")
                     && r.err.contains("skipped: 13-30.json, 14_14.json"),
                 r.err.constData());
    }

    /** The mistakes of someone new to the command line get a message that says what to type. */
    void newcomersMistakesAreExplained()
    {
        QTemporaryDir tmp;
        const QString take = dataPath(QStringLiteral("cmu/bvh/13_29.bvh"));
        // The project named without its suffix is NAME.mocapcut, for every action.
        QCOMPARE(runCli({"project", "new", tmp.filePath(QStringLiteral("lib"))}).exitCode, 0);
        QVERIFY(QFileInfo::exists(tmp.filePath(QStringLiteral("lib.mocapcut"))));
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("lib"))));
        const QString p = tmp.filePath(QStringLiteral("lib.mocapcut"));
        // The take first: not "not valid JSON", but which comes first.
        CliRun r = runCli({"project", "add", take, tmp.filePath(QStringLiteral("lib"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("13_29.bvh is a take, not a project: the project file (.mocapcut) comes first"), r.err.constData());
        QVERIFY2(r.err.contains("as in project add PROJECT TAKE"), r.err.constData());
        r = runCli({"project", "import-truth", dataPath(QStringLiteral("groundtruth")), p});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("is a folder, not a project") && r.err.contains("as in project import-truth PROJECT --gt-dir DIR"),
                 r.err.constData());
        // A project named after a folder beside it is NAME.mocapcut, not a mistake.
        QVERIFY(QDir(tmp.path()).mkdir(QStringLiteral("takes")));
        QCOMPARE(runCli({"project", "new", tmp.filePath(QStringLiteral("takes"))}).exitCode, 0);
        QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("takes.mocapcut"))).isFile());
        QCOMPARE(runCli({"project", "show", tmp.filePath(QStringLiteral("takes"))}).exitCode, 0);
        QCOMPARE(runCli({"project", "add", tmp.filePath(QStringLiteral("lib")), take, "--no-detect"}).exitCode, 0);
        // A mistyped folder does not exist (it is no "unknown file type").
        r = runCli({"detect", tmp.filePath(QStringLiteral("takes_2026/"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("does not exist") && !r.err.contains("unknown file type"), r.err.constData());
        // Folders where options are expected.
        r = runCli({"export", take, tmp.filePath(QStringLiteral("clips"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--out " + tmp.filePath(QStringLiteral("clips")).toUtf8()), r.err.constData());
        r = runCli({"export", take, tmp.filePath(QStringLiteral("nosuch.bvh"))}); // a second take, not a folder
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(!r.err.contains("--out"), r.err.constData());
        r = runCli({"project", "add", p, "--gt-dir", tmp.path()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--gt-dir is for project import-truth"), r.err.constData());
        // Ground truth from a folder that has none for the project's takes: nothing imported, exit 2.
        r = runCli({"project", "import-truth", p, "--gt-dir", dataPath(QStringLiteral("cmu/bvh"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("nothing was imported"), r.err.constData());
        // An existing file as the output folder.
        const QString file = tmp.filePath(QStringLiteral("notes.txt"));
        QFile notes(file);
        QVERIFY(notes.open(QIODevice::WriteOnly));
        notes.close();
        r = runCli({"export", take, "--out", file});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("notes.txt is a file, not a folder"), r.err.constData());
        // An unknown detector lists every one --method takes, the library too where it can be used.
        r = runCli({"project", "detect", p, "--method", "swingg"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(", library"), r.err.constData());
    }

    void brokenAndNewerProjects()
    {
        CliRun r = runCli({"project", "show", dataPath(QStringLiteral("projects/broken_cuts_unsorted.mocapcut"))});
        QCOMPARE(r.exitCode, 2);
        // The take by its file, what is wrong, and where in the file.
        QVERIFY2(r.err.contains("13_29.bvh: cut 2 frame: frame 420 is not after the previous cut at frame 1310"), r.err.constData());
        QVERIFY2(r.err.contains("takes[0].cuts[1].frame"), r.err.constData());
        r = runCli({"project", "show", dataPath(QStringLiteral("projects/broken_not_json.mocapcut"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("broken_not_json.mocapcut:4:"), r.err.constData());

        QTemporaryDir tmp;
        const QString newer = tmp.filePath(QStringLiteral("newer.mocapcut"));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("projects/newer_version.mocapcut")), newer));
        QFile::setPermissions(newer, QFile::ReadOwner | QFile::WriteOwner);
        const QByteArray before = fileBytes(newer);
        r = runCli({"project", "add", newer, dataPath(QStringLiteral("cmu/bvh/13_29.bvh"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("newer MocapCut"));
        QCOMPARE(runCli({"project", "new", newer, "--force"}).exitCode, 2);
        QCOMPARE(fileBytes(newer), before);

        // v1 still opens
        r = runCli({"project", "show", dataPath(QStringLiteral("projects/v1_single_take.mocapcut"))});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject show = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(show.value(QStringLiteral("formatVersion")).toInt(), 1);
        QCOMPARE(show.value(QStringLiteral("takes")).toArray()[0].toObject().value(QStringLiteral("clips")).toArray()[1].toObject()
                     .value(QStringLiteral("label")).toString(), QStringLiteral("jumping jacks"));
    }

    void exportTakeWithCuts()
    {
        QTemporaryDir tmp;
        const QString take = dataPath(QStringLiteral("cmu/bvh/13_29.bvh"));
        CliRun r = runCli({"export", take, "--out", tmp.path(), "--cuts", "1200,300", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray clips = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.size(), 3);
        QCOMPARE(clips[1].toObject().value(QStringLiteral("start")).toInt(), 300);
        QCOMPARE(clips[1].toObject().value(QStringLiteral("end")).toInt(), 1199);
        Take src, back;
        LoadError error;
        QVERIFY(readTake(take, src, error));
        QVERIFY(readTake(tmp.filePath(clips[1].toObject().value(QStringLiteral("file")).toString()), back, error));
        QCOMPARE(back.motion, src.motion.slice(300, 1199));
        QCOMPARE(back.skeleton, src.skeleton);

        // pick a frame: only its clip
        QTemporaryDir tmp2;
        r = runCli({"export", take, "--out", tmp2.path(), "--frame", "700", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray one = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("clips")).toArray();
        QCOMPARE(one.size(), 1);
        QVERIFY(one[0].toObject().value(QStringLiteral("start")).toInt() <= 700);
        QVERIFY(one[0].toObject().value(QStringLiteral("end")).toInt() >= 700);

        QCOMPARE(runCli({"export", take, "--out", tmp.path(), "--cuts", "0,12"}).exitCode, 1);
        QCOMPARE(runCli({"export", take, "--out", tmp.path(), "--cuts", "a,b"}).exitCode, 1);
        QCOMPARE(runCli({"export", take}).exitCode, 1);
        QCOMPARE(runCli({"export", take, "--out", tmp.path(), "--frame", "99999"}).exitCode, 1);
        QCOMPARE(runCli({"export", tmp.filePath(QStringLiteral("none.bvh")), "--out", tmp.path()}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliProject)
#include "tst_cliproject.moc"
