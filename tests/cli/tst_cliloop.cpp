// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli loop end to end: a clip of a project segmented by the ground truth gives a
// loop of whole cycles in JSON, a clip of two actions is refused with the reason, and a
// bad take or clip is a clear error with exit code 2 (a bad option value: 1).
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "clirunner.h"
#include "documenttesthelpers.h"

using mocapcut::testing::CliRun;
using mocapcut::testing::dataPath;
using mocapcut::testing::makeCliProject;
using mocapcut::testing::runCli;

class TestCliLoop : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
        QVERIFY(mDir.isValid());
        mProject = mDir.filePath(QStringLiteral("exercises.mocapcut"));
        QVERIFY(makeCliProject(mProject, {dataPath(QStringLiteral("cmu/bvh/13_29.bvh"))}));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("import-truth"), mProject, QStringLiteral("--gt-dir"),
                         dataPath(QStringLiteral("groundtruth"))}).exitCode, 0);
    }

    void loopOfAClip()
    {
        // Clip 1 is the jumping jacks (frames 0-468, the T-pose frame 0 included).
        const auto r = runCli({QStringLiteral("loop"), mProject, QStringLiteral("--take"), QStringLiteral("13_29"),
                               QStringLiteral("--clip"), QStringLiteral("1"), QStringLiteral("--blend"), QStringLiteral("12"),
                               QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("label")).toString(), QStringLiteral("JumpJack"));
        QVERIFY(o.value(QStringLiteral("found")).toBool());
        const QJsonObject loop = o.value(QStringLiteral("loop")).toObject();
        QVERIFY(loop.value(QStringLiteral("first")).toInt() >= 1);  // never the T-pose
        QVERIFY(loop.value(QStringLiteral("last")).toInt() <= 468);
        QVERIFY(loop.value(QStringLiteral("cycles")).toInt() >= 1);
        QVERIFY(o.value(QStringLiteral("seamRatio")).toDouble() * 5 < o.value(QStringLiteral("naiveSeamRatio")).toDouble());
        QVERIFY(o.value(QStringLiteral("blend")).toObject().value(QStringLiteral("seamRatio")).toDouble() <= 1.5);
        // --cycles fixes the count.
        const auto three = runCli({QStringLiteral("loop"), mProject, QStringLiteral("--clip"), QStringLiteral("1"),
                                   QStringLiteral("--cycles"), QStringLiteral("3"), QStringLiteral("--json")});
        QCOMPARE(three.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(three.out).object().value(QStringLiteral("loop")).toObject().value(QStringLiteral("cycles")).toInt(), 3);
    }

    void refusal()
    {
        const auto r = runCli({QStringLiteral("loop"), dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), QStringLiteral("--range"),
                               QStringLiteral("2310:3252")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("No repeating cycle found in frames 2310-3252."), r.out.constData());
    }

    void errors()
    {
        auto r = runCli({QStringLiteral("loop"), mProject, QStringLiteral("--take"), QStringLiteral("nope"), QStringLiteral("--clip"), QStringLiteral("1")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the project has no take 'nope'"), r.err.constData());
        r = runCli({QStringLiteral("loop"), mProject, QStringLiteral("--clip"), QStringLiteral("99")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("there is no clip 99; take '13_29' has 6 clip"), r.err.constData());
        r = runCli({QStringLiteral("loop"), dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), QStringLiteral("--range"), QStringLiteral("10:99999")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("not inside the take"));
        r = runCli({QStringLiteral("loop"), mProject, QStringLiteral("--clip"), QStringLiteral("0")});
        QCOMPARE(r.exitCode, 1);
        r = runCli({QStringLiteral("loop"), mProject});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--clip N or --range A:B"));
        r = runCli({QStringLiteral("loop"), dataPath(QStringLiteral("does-not-exist.bvh")), QStringLiteral("--clip"), QStringLiteral("1")});
        QCOMPARE(r.exitCode, 2);
    }

private:
    QTemporaryDir mDir;
    QString mProject;
};

QTEST_GUILESS_MAIN(TestCliLoop)
#include "tst_cliloop.moc"
