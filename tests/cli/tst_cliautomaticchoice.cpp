// SPDX-License-Identifier: GPL-3.0-or-later
// The Automatic detector's choice (leave-one-take-out over a project's curated takes) is kept
// in the project's cache folder: the next `project add` or `detect --library` of a project
// whose curated takes did not change reuses it, a curation change or a damaged file computes
// it again.
#include "clirunner.h"
#include "documenttesthelpers.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

QString take(const char *name) { return dataPath(QStringLiteral("cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh")); }

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

void writeJson(const QString &path, const QJsonObject &o)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(o).toJson());
}

/** A ground truth of 13_30 in a folder of its own: the project's third curated take. */
QString truthOf1330(const QTemporaryDir &dir)
{
    const QString gt = dir.filePath(QStringLiteral("gt1330"));
    QDir().mkpath(gt);
    QFile::copy(dataPath(QStringLiteral("groundtruth/13_30.json")), gt + QStringLiteral("/13_30.json"));
    return gt;
}

} // namespace

class TestCliAutomaticChoice : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    void choiceIsKeptUntilTheCurationChanges()
    {
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
        const QString kept = dir.filePath(QStringLiteral("lib.mocapcut-cache/automatic-choice.json"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        CliRun r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("13_29"), take("14_14"), take("13_30"),
                           QStringLiteral("--no-detect")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        // 13_29 and 14_14 curated (tests/data/groundtruth has only their take names paired with
        // these files; 13_30 stays uncurated until its truth is imported below).
        const QString gt = dir.filePath(QStringLiteral("gt"));
        QDir().mkpath(gt);
        for (const char *t : {"13_29", "14_14"})
            QVERIFY(QFile::copy(dataPath(QStringLiteral("groundtruth/%1.json").arg(QLatin1String(t))), gt + QStringLiteral("/%1.json").arg(QLatin1String(t))));
        // --no-detect: 13_30 is not proposed again from them, so the choice is first made below.
        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), gt, QStringLiteral("--no-detect")});
        QVERIFY2(r.exitCode == 0, r.err.constData());

        // First Automatic proposal: computed (stderr says so), explained, kept.
        const QStringList detect{QStringLiteral("detect"), take("13_31"), QStringLiteral("--library"), p, QStringLiteral("--json")};
        r = runCli(detect);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.contains("choosing the detector: 2 curated takes each held out"), r.err.constData());
        QVERIFY2(r.err.contains("on 2 curated takes"), r.err.constData());
        QByteArray explanation; // "Learned from this project: … on 2 curated takes." or "Change points (…): …"
        for (const QByteArray &line : r.err.split('\n'))
            if (line.contains("edits per take"))
                explanation = line;
        QVERIFY2(!explanation.isEmpty(), r.err.constData());
        QJsonObject choice = readJson(kept);
        QCOMPARE(choice.value(QStringLiteral("heldOutTakes")).toInt(), 2);
        const QString method = choice.value(QStringLiteral("method")).toString();
        QVERIFY2(method == QLatin1String("library") || method == QLatin1String("changepoint"), qPrintable(method));
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QStringLiteral("method")).toString(), method);

        // The same curated takes: the kept choice, not computed again; same explanation.
        r = runCli({QStringLiteral("project"), QStringLiteral("add"), p, take("14_20")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(!r.err.contains("choosing the detector"), r.err.constData());
        QVERIFY2(r.err.contains(explanation), r.err.constData());

        // It is the kept file that decides: flipped (same key), the next proposal follows it.
        const QString other = method == QLatin1String("library") ? QStringLiteral("changepoint") : QStringLiteral("library");
        choice.insert(QStringLiteral("method"), other);
        writeJson(kept, choice);
        r = runCli(detect);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(!r.err.contains("choosing the detector"), r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QStringLiteral("method")).toString(), other);

        // A damaged file is computed again and rewritten.
        {
            QFile f(kept);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write("{ not json");
        }
        r = runCli(detect);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.contains("choosing the detector"), r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QStringLiteral("method")).toString(), method);
        QCOMPARE(readJson(kept).value(QStringLiteral("method")).toString(), method);

        // A third curated take changes what the choice is learned from: computed again, on 3.
        // (import-truth makes it when it proposes 14_20 again with the change points' candidates.)
        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), truthOf1330(dir)});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QByteArray importErr = r.err;
        r = runCli(detect);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2((importErr + r.err).count("choosing the detector: 3 curated takes") == 1, (importErr + r.err).constData());
        QCOMPARE(readJson(kept).value(QStringLiteral("heldOutTakes")).toInt(), 3);
    }
};

QTEST_GUILESS_MAIN(TestCliAutomaticChoice)
#include "tst_cliautomaticchoice.moc"
