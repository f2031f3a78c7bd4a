// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli detect --jobs N: a library processed in parallel gives the same
// results as one by one, in input order, with a progress line per take on stderr;
// a failing file is reported and skipped and never stops the batch.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "clirunner.h"

using mocapcut::testing::CliRun;
using mocapcut::testing::runCli;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

QList<QJsonObject> jsonLines(const QByteArray &out)
{
    QList<QJsonObject> objects;
    for (const QByteArray &line : out.trimmed().split('\n')) {
        if (line.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject()) {
            qWarning("not a JSON line: %s", line.constData());
            objects << QJsonObject();
            continue;
        }
        objects << doc.object();
    }
    return objects;
}

/** The result without its timing, which differs from run to run. */
QJsonObject withoutTiming(QJsonObject o)
{
    o.remove(QStringLiteral("timing"));
    return o;
}

/** Progress lines "[k/n] name" of stderr. */
QStringList progressLines(const QByteArray &err)
{
    QStringList lines;
    static const QRegularExpression re(QStringLiteral("^\\[(\\d+)/(\\d+)\\] (.+)$"));
    for (const QString &line : QString::fromUtf8(err).split(QLatin1Char('\n')))
        if (re.match(line).hasMatch())
            lines << line;
    return lines;
}

} // namespace

class TestCliBatch : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    void sameResultsInInputOrder_data()
    {
        QTest::addColumn<QString>("jobs");
        QTest::newRow("1 job") << QStringLiteral("1");
        QTest::newRow("2 jobs") << QStringLiteral("2");
        QTest::newRow("4 jobs") << QStringLiteral("4");
        QTest::newRow("one per core") << QStringLiteral("0");
    }
    void sameResultsInInputOrder()
    {
        QFETCH(QString, jobs);
        const QStringList files{kData + QStringLiteral("/cmu/bvh/13_29.bvh"), kData + QStringLiteral("/broken/amc_nan.amc"),
                                kData + QStringLiteral("/cmu/bvh/13_30.bvh"), kData + QStringLiteral("/cmu/asf_amc/02_05.amc"),
                                kData + QStringLiteral("/cmu/bvh/14_14.bvh")};
        // The swing rule: many candidates per take, so a result out of order cannot pass.
        const CliRun sequential = runCli(QStringList{QStringLiteral("detect"), QStringLiteral("--method"), QStringLiteral("swing"), QStringLiteral("--jsonl")} + files);
        const CliRun batch = runCli(QStringList{QStringLiteral("detect"), QStringLiteral("--method"), QStringLiteral("swing"), QStringLiteral("--jsonl"),
                                                QStringLiteral("--jobs"), jobs} + files);
        QCOMPARE(sequential.exitCode, 2);
        QCOMPARE(batch.exitCode, 2); // a file failed, the others were processed
        const QList<QJsonObject> expected = jsonLines(sequential.out);
        const QList<QJsonObject> got = jsonLines(batch.out);
        QCOMPARE(got.size(), 4);
        QCOMPARE(got.size(), expected.size());
        const QStringList goodFiles{files[0], files[2], files[3], files[4]};
        for (int i = 0; i < got.size(); ++i) {
            QCOMPARE(got[i].value(QStringLiteral("file")).toString(), goodFiles[i]); // input order
            QVERIFY(got[i].value(QStringLiteral("candidates")).toArray().size() > 3);
            QCOMPARE(withoutTiming(got[i]), withoutTiming(expected[i]));
        }
        // One progress line per take, counting up, the broken one included, and its error message.
        const QStringList progress = progressLines(batch.err);
        QCOMPARE(progress.size(), files.size());
        QStringList names;
        for (int k = 0; k < progress.size(); ++k) {
            QVERIFY2(progress[k].startsWith(QStringLiteral("[%1/%2] ").arg(k + 1).arg(files.size())), qPrintable(progress[k]));
            names << progress[k].section(QLatin1Char(' '), 1);
        }
        names.sort();
        QCOMPARE(names, (QStringList{QStringLiteral("02_05.amc"), QStringLiteral("13_29.bvh"), QStringLiteral("13_30.bvh"),
                                     QStringLiteral("14_14.bvh"), QStringLiteral("amc_nan.amc")}));
        QVERIFY2(batch.err.contains(files[1].toUtf8() + ':'), batch.err.constData());
    }

    void directoryOfTakes()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("sub")));
        QVERIFY(QFile::copy(kData + QStringLiteral("/cmu/bvh/13_31.bvh"), dir.filePath(QStringLiteral("b.bvh"))));
        QVERIFY(QFile::copy(kData + QStringLiteral("/cmu/bvh/13_30.bvh"), dir.filePath(QStringLiteral("sub/c.bvh"))));
        QVERIFY(QFile::copy(kData + QStringLiteral("/cmu/bvh/13_30.bvh"), dir.filePath(QStringLiteral("notes.txt"))));
        QFile broken(dir.filePath(QStringLiteral("a.bvh")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n");
        broken.close();
        const CliRun r = runCli({QStringLiteral("detect"), dir.path(), QStringLiteral("--jobs"), QStringLiteral("2"), QStringLiteral("--jsonl")});
        QCOMPARE(r.exitCode, 2);
        const QList<QJsonObject> got = jsonLines(r.out);
        QCOMPARE(got.size(), 2); // a.bvh fails, notes.txt is not a take
        QCOMPARE(got[0].value(QStringLiteral("file")).toString(), dir.filePath(QStringLiteral("b.bvh")));
        QCOMPARE(got[1].value(QStringLiteral("file")).toString(), dir.filePath(QStringLiteral("sub/c.bvh")));
        QCOMPARE(got[1].value(QStringLiteral("frames")).toInt(), 2466);
        QCOMPARE(progressLines(r.err).size(), 3);
        QVERIFY2(r.err.contains(dir.filePath(QStringLiteral("a.bvh")).toUtf8() + ':'), r.err.constData());
    }

    void allGoodExitsZero()
    {
        const CliRun r = runCli({QStringLiteral("detect"), QStringLiteral("--jobs"), QStringLiteral("2"), QStringLiteral("--jsonl"),
                                 kData + QStringLiteral("/cmu/bvh/13_29.bvh"), kData + QStringLiteral("/cmu/bvh/13_31.bvh")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(jsonLines(r.out).size(), 2);
        QCOMPARE(progressLines(r.err).size(), 2);
    }

    void tableOutput()
    {
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        const CliRun sequential = runCli({QStringLiteral("detect"), take, take});
        const CliRun batch = runCli({QStringLiteral("detect"), QStringLiteral("--jobs"), QStringLiteral("2"), take, take});
        QCOMPARE(batch.exitCode, 0);
        // Same table apart from the timing line.
        static const QRegularExpression timing(QStringLiteral("load [0-9.]+ ms, analysis [0-9.]+ ms"));
        QCOMPARE(QString::fromUtf8(batch.out).replace(timing, QString()), QString::fromUtf8(sequential.out).replace(timing, QString()));
    }

    void badJobs_data()
    {
        QTest::addColumn<QString>("value");
        QTest::newRow("negative") << QStringLiteral("-1");
        QTest::newRow("word") << QStringLiteral("many");
        QTest::newRow("huge") << QStringLiteral("100000");
    }
    void badJobs()
    {
        QFETCH(QString, value);
        const CliRun r = runCli({QStringLiteral("detect"), QStringLiteral("--jobs"), value, kData + QStringLiteral("/cmu/bvh/13_29.bvh")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--jobs"));
        QVERIFY(r.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCliBatch)
#include "tst_clibatch.moc"
