// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: `project add` proposes with the project's detector and records it, `project
// import-truth` curates, `project stats` scores the proposals; the counts agree with the
// protocol recomputed here from the cut lists it reports.
#include "clirunner.h"
#include "documenttesthelpers.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

QString take(const char *name) { return dataPath(QStringLiteral("cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh")); }

std::vector<int> frames(const QJsonValue &v)
{
    std::vector<int> out;
    for (const QJsonValue &f : v.toArray())
        out.push_back(f.toInt());
    return out;
}

/** The edit protocol written out again: greedy nearest-first one-to-one matching within 0.5 s, a drag beyond 0.1 s. */
struct Recount {
    int matched = 0, moved = 0, deleted = 0, inserted = 0;
};
Recount recount(const std::vector<int> &proposed, const std::vector<int> &curated, double fps)
{
    std::vector<std::tuple<int, int, int>> pairs; // distance, curated index, proposed index
    for (int c = 0; c < int(curated.size()); ++c)
        for (int p = 0; p < int(proposed.size()); ++p)
            if (std::abs(proposed[p] - curated[c]) <= 0.5 * fps)
                pairs.emplace_back(std::abs(proposed[p] - curated[c]), c, p);
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> usedC(curated.size()), usedP(proposed.size());
    Recount r;
    for (const auto &[d, c, p] : pairs) {
        if (usedC[c] || usedP[p])
            continue;
        usedC[c] = usedP[p] = true;
        ++r.matched;
        r.moved += d / fps > 0.1 + 1e-9 ? 1 : 0;
    }
    r.deleted = int(proposed.size()) - r.matched;
    r.inserted = int(curated.size()) - r.matched;
    return r;
}

QJsonObject statsJson(const QString &project)
{
    const CliRun r = runCli({QStringLiteral("project"), QStringLiteral("stats"), project, QStringLiteral("--json")});
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

} // namespace

class TestCliProjectStats : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    /**
     * 13_29 and 14_14 added to an empty project (change points), curated from their ground
     * truth; 13_30 added then with the library (learned from the two), curated too: every take
     * scored.
     */
    void addThenImportTruthIsACuration()
    {
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
        const QString truth = dataPath(QStringLiteral("groundtruth"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        CliRun r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_29"), take("14_14")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truth});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        // The user asks for the library (without --method the Automatic choice decides, below).
        r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_30"), QStringLiteral("--method"), QStringLiteral("library")});
        QVERIFY2(r.exitCode == 0, r.err.constData());

        // Before 13_30 is curated: listed apart, not pooled.
        QJsonObject stats = statsJson(p);
        QCOMPARE(stats.value(QStringLiteral("takes")).toArray().size(), 2);
        const QJsonArray waiting = stats.value(QStringLiteral("uncurated")).toArray();
        QCOMPARE(waiting.size(), 1);
        QCOMPARE(waiting[0].toObject().value(QStringLiteral("take")).toString(), QStringLiteral("13_30"));
        QCOMPARE(waiting[0].toObject().value(QStringLiteral("method")).toString(), QStringLiteral("library"));

        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truth});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        stats = statsJson(p);
        const QJsonArray takes = stats.value(QStringLiteral("takes")).toArray();
        QCOMPARE(takes.size(), 3);
        QVERIFY(stats.value(QStringLiteral("uncurated")).toArray().isEmpty());
        const std::map<QString, QString> methods{{QStringLiteral("13_29"), QStringLiteral("changepoint")},
                                                 {QStringLiteral("14_14"), QStringLiteral("changepoint")},
                                                 {QStringLiteral("13_30"), QStringLiteral("library")}};
        const std::map<QString, std::vector<int>> trueCuts{{QStringLiteral("13_29"), {505, 1345, 1897, 2749, 3781}},
                                                           {QStringLiteral("13_30"), {217, 805, 1417, 1933}},
                                                           {QStringLiteral("14_14"), {493, 1033, 1633, 2281, 3589}}};
        std::map<QString, int> pooled;
        const QStringList counts{QStringLiteral("proposedCuts"), QStringLiteral("curatedCuts"), QStringLiteral("matched"),
                                 QStringLiteral("moved"), QStringLiteral("deleted"), QStringLiteral("inserted"),
                                 QStringLiteral("edits"), QStringLiteral("byHand"), QStringLiteral("labelsProposed"),
                                 QStringLiteral("labelsAccepted")};
        for (const QJsonValue &v : takes) {
            const QJsonObject t = v.toObject();
            const QString name = t.value(QStringLiteral("take")).toString();
            QCOMPARE(t.value(QStringLiteral("method")).toString(), methods.at(name));
            const std::vector<int> proposed = frames(t.value(QStringLiteral("proposed")));
            const std::vector<int> curated = frames(t.value(QStringLiteral("curated")));
            QCOMPARE(curated.size(), trueCuts.at(name).size());
            const double fps = t.value(QStringLiteral("fps")).toDouble();
            QVERIFY(qAbs(fps - 120.0) < 0.01);
            const Recount expected = recount(proposed, curated, fps);
            QCOMPARE(t.value(QStringLiteral("proposedCuts")).toInt(), int(proposed.size()));
            QCOMPARE(t.value(QStringLiteral("curatedCuts")).toInt(), int(curated.size()));
            QCOMPARE(t.value(QStringLiteral("matched")).toInt(), expected.matched);
            QCOMPARE(t.value(QStringLiteral("moved")).toInt(), expected.moved);
            QCOMPARE(t.value(QStringLiteral("deleted")).toInt(), expected.deleted);
            QCOMPARE(t.value(QStringLiteral("inserted")).toInt(), expected.inserted);
            QCOMPARE(t.value(QStringLiteral("edits")).toInt(), expected.deleted + expected.inserted + expected.moved);
            QCOMPARE(t.value(QStringLiteral("byHand")).toInt(), int(curated.size()));
            const int labelsProposed = t.value(QStringLiteral("labelsProposed")).toInt();
            const int labelsAccepted = t.value(QStringLiteral("labelsAccepted")).toInt();
            QVERIFY(labelsAccepted <= labelsProposed);
            if (name == QLatin1String("13_30")) {
                QVERIFY(labelsProposed >= 3); // the library knows every exercise of 13_30 but Jog
                QVERIFY(labelsAccepted >= 3);
                QVERIFY(expected.matched >= 3);
            } else {
                QCOMPARE(labelsProposed, 0); // the change points label nothing
            }
            for (const QString &key : counts)
                pooled[key] += t.value(key).toInt();
        }
        const QJsonObject p0 = stats.value(QStringLiteral("pooled")).toObject();
        QCOMPARE(p0.value(QStringLiteral("takes")).toInt(), 3);
        for (const QString &key : counts)
            QCOMPARE(p0.value(key).toInt(), pooled[key]);
        QCOMPARE(p0.value(QStringLiteral("byHand")).toInt(), 14);

        // The table: a row per take and the pooled line.
        r = runCli({QStringLiteral("project"), QStringLiteral("stats"), p});
        QCOMPARE(r.exitCode, 0);
        for (const char *word : {"13_29", "13_30", "14_14", "library", "changepoint", "pooled", "by hand"})
            QVERIFY2(r.out.contains(word), r.out.constData());

        // Without --method, a take added to a project with curated takes gets the Automatic
        // choice (leave-one-take-out over them), and stderr says why.
        r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_31")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.contains("edits per take") && r.err.contains("on 3 curated take"), r.err.constData());
        const QJsonArray added = statsJson(p).value(QStringLiteral("uncurated")).toArray();
        QCOMPARE(added.size(), 1);
        QCOMPARE(added[0].toObject().value(QStringLiteral("method")).toString(),
                 r.err.contains("Learned from this project") ? QStringLiteral("library") : QStringLiteral("changepoint"));
    }

    /**
     * Every take added first, then one curated from its ground truth: as in the editor, the other
     * takes (no decision of the user yet) are proposed again from it, so their records are the
     * library's; --no-detect keeps the change points they had.
     */
    void importTruthProposesTheUndecidedTakesAgain()
    {
        QTemporaryDir dir;
        const QString truth = dir.filePath(QStringLiteral("truth"));
        QVERIFY(QDir().mkpath(truth));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/13_29.json")), truth + QStringLiteral("/13_29.json")));
        for (const bool noDetect : {false, true}) {
            const QString p = dir.filePath(noDetect ? QStringLiteral("kept.mocapcut") : QStringLiteral("again.mocapcut"));
            QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
            CliRun r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_29"), take("13_30")});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QStringList args{QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truth};
            if (noDetect)
                args << QStringLiteral("--no-detect");
            r = runCli(args);
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QCOMPARE(r.out.contains("proposed again"), !noDetect);
            const QJsonArray waiting = statsJson(p).value(QStringLiteral("uncurated")).toArray();
            QCOMPARE(waiting.size(), 1);
            const QJsonObject t = waiting[0].toObject();
            QCOMPARE(t.value(QStringLiteral("take")).toString(), QStringLiteral("13_30"));
            QCOMPARE(t.value(QStringLiteral("method")).toString(), noDetect ? QStringLiteral("changepoint") : QStringLiteral("library"));
            QVERIFY(!t.value(QStringLiteral("proposed")).toArray().isEmpty());
            // Suggestions only, as the editor proposes: no clip label is set for the user.
            const QJsonArray clips = QJsonDocument::fromJson(runCli({QStringLiteral("project"), QStringLiteral("show"), p}).out)
                                         .object().value(QStringLiteral("takes")).toArray().at(1).toObject().value(QStringLiteral("clips")).toArray();
            int suggested = 0;
            for (const QJsonValue &c : clips) {
                QVERIFY(c.toObject().value(QStringLiteral("label")).toString().isEmpty());
                suggested += c.toObject().contains(QStringLiteral("suggestion")) ? 1 : 0;
            }
            QCOMPARE(suggested > 0, !noDetect);
            // The same truth again changes no curation: nothing is proposed again.
            r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truth});
            QVERIFY2(r.exitCode == 0 && !r.out.contains("proposed again"), r.out.constData());
        }
    }

    /**
     * With only subject 13 curated, 14_14's labels come from another person's take: the JSON says
     * samePerformer false and stderr says to check them; 13_30 (subject 13) gets neither.
     */
    void labelsFromAnotherPerformerAreFlagged()
    {
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("one.mocapcut"));
        const QString truth = dir.filePath(QStringLiteral("truth"));
        QVERIFY(QDir().mkpath(truth));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/13_29.json")), truth + QStringLiteral("/13_29.json")));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_29"), QStringLiteral("--no-detect")}).exitCode, 0);
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truth}).exitCode, 0);
        for (const char *name : {"13_30", "14_14"}) {
            const bool other = QByteArray(name) == "14_14";
            const CliRun r = runCli({QStringLiteral("detect"), take(name), QStringLiteral("--method"), QStringLiteral("library"),
                                     QStringLiteral("--library"), p, QStringLiteral("--json")});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            const QJsonObject o = QJsonDocument::fromJson(r.out).object();
            QCOMPARE(o.value(QStringLiteral("samePerformer")).toBool(true), !other);
            const QJsonArray clips = o.value(QStringLiteral("clips")).toArray();
            QVERIFY(std::any_of(clips.begin(), clips.end(), [](const QJsonValue &c) { return c.toObject().value(QStringLiteral("label")).isString(); }));
            QCOMPARE(r.err.contains("no curated take is of the performer of 1 take"), other);
        }
    }

    /** Takes added without detection have no record; bad input exits 2 (a file) or 1 (arguments). */
    /**
     * A library is mostly takes not curated yet: the table names the first ten and says how many
     * more (thousands of names on one line buried it); --json lists every one.
     */
    void manyUncuratedTakesAreCountedNotAllNamed()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("takes"));
        QVERIFY(QDir().mkpath(folder));
        constexpr int kTakes = 12;
        for (int i = 1; i <= kTakes; ++i)
            QVERIFY(QFile::copy(take("13_30"), folder + QStringLiteral("/take-%1.bvh").arg(i, 2, 10, QLatin1Char('0'))));
        const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("add"), p, folder}).exitCode, 0);
        const CliRun r = runCli({QStringLiteral("project"), QStringLiteral("stats"), p});
        QCOMPARE(r.exitCode, 0);
        const QString out = QString::fromUtf8(r.out);
        const QString line = out.mid(out.indexOf(QStringLiteral("Not curated yet")));
        QVERIFY2(line.startsWith(QStringLiteral("Not curated yet, so not scored (12 takes): take-01, take-02,")), qPrintable(out));
        QVERIFY2(line.contains(QStringLiteral("take-10 \u2026 and 2 more (--json lists them all)")), qPrintable(out));
        QVERIFY2(!line.contains(QStringLiteral("take-11")) && !line.contains(QStringLiteral("take-12")), qPrintable(out));
        QCOMPARE(statsJson(p).value(QStringLiteral("uncurated")).toArray().size(), kTakes);
    }

    void noRecordAndBadInput()
    {
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_30"), QStringLiteral("--no-detect")}).exitCode, 0);
        const QJsonObject stats = statsJson(p);
        QVERIFY(stats.value(QStringLiteral("takes")).toArray().isEmpty());
        QCOMPARE(stats.value(QStringLiteral("takesWithoutProposal")).toInt(), 1);
        QCOMPARE(stats.value(QStringLiteral("pooled")).toObject().value(QStringLiteral("edits")).toInt(), 0);

        CliRun r = runCli({QStringLiteral("project"), QStringLiteral("stats"), dir.filePath(QStringLiteral("nope.mocapcut"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("nope.mocapcut"), r.err.constData());
        r = runCli({QStringLiteral("project"), QStringLiteral("stats"), take("13_30")}); // a take, not a project
        QCOMPARE(r.exitCode, 1);
        r = runCli({QStringLiteral("project"), QStringLiteral("stats"), p, take("13_30")});
        QCOMPARE(r.exitCode, 1);
        // The ground-truth folder given as an argument: the message says how to give it.
        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, dir.path()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("--gt-dir %1").arg(dir.path()).toUtf8()), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliProjectStats)
#include "tst_cliprojectstats.moc"
