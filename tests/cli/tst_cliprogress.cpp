// SPDX-License-Identifier: GPL-3.0-or-later
// Progress of the takes analysed when a project's caches are missing: on a terminal one line
// rewritten with \r; in a log (stderr not a terminal, as here) whole lines, at most one per
// tenth of the takes, ending with the last.
#include "clirunner.h"
#include "documenttesthelpers.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

class TestCliProgress : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    void progressInALogIsWholeLines()
    {
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("p.mocapcut"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode, 0);
        QStringList add{QStringLiteral("project"), QStringLiteral("add"), p, QStringLiteral("--no-detect")};
        for (const char *t : {"13_29", "13_30", "14_14"})
            add << dataPath(QStringLiteral("cmu/bvh/%1.bvh").arg(QLatin1String(t)));
        QCOMPARE(runCli(add).exitCode, 0);
        QVERIFY(QDir(p + QStringLiteral("-cache")).removeRecursively());

        const CliRun r = runCli({QStringLiteral("project"), QStringLiteral("cache"), p});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(!r.err.contains('\r'), r.err.constData());
        QVERIFY2(r.err.contains("analysing 3 takes without a feature cache"), r.err.constData());
        int progressLines = 0;
        for (const QByteArray &line : r.err.split('\n'))
            progressLines += line.startsWith('[') ? 1 : 0;
        QCOMPARE(progressLines, 3); // a tenth of 3 takes is less than one: every take
        QVERIFY2(r.err.contains("[3/3] "), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliProgress)
#include "tst_cliprogress.moc"
