// SPDX-License-Identifier: GPL-3.0-or-later
// Ground truth with cut windows (CMU 86_09, another lab's annotation) through every CLI verb
// that reads ground truth: `evaluate` (one take and folder mode) and `project import-truth`.
// A real file is scored as score_cuts.py scores it (a detection inside a cut's window matches
// it); hand-broken copies of it (a window that misses its cut, a window of no cut, overlapping
// or unordered segments) give exit 2 with a message naming the file and the cut or segment,
// and leave the project file as it was.
#include "analysis/evaluation.h"
#include "clirunner.h"
#include "documenttesthelpers.h"
#include "scorecutsrunner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <functional>

using namespace mocapcut;
using mocapcut::testing::runCli;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);
const QString kTruth = kData + QStringLiteral("/groundtruth/subject86/86_09.json");
const QString kTake = kData + QStringLiteral("/cmu/asf_amc/86_09.amc");

bool writeBytes(const QString &path, const QByteArray &data)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(data) == data.size();
}

QJsonObject realTruth()
{
    return QJsonDocument::fromJson(testing::fileBytes(kTruth)).object();
}

/** The real file with element index of array key replaced by edit(element). */
QJsonObject withElement(const QString &key, int index, const std::function<void(QJsonObject &)> &edit)
{
    QJsonObject root = realTruth();
    QJsonArray array = root.value(key).toArray();
    QJsonObject element = array.at(index).toObject();
    edit(element);
    array[index] = element;
    root[key] = array;
    return root;
}

} // namespace

class TestGroundTruthInput : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;
    QString mProject;

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
        QVERIFY(mDir.isValid());
        mProject = mDir.filePath(QStringLiteral("p86.mocapcut"));
        QVERIFY(testing::makeCliProject(mProject, {kTake}));
    }

    void realFileIsRead()
    {
        QString error;
        const auto gt = GroundTruth::readFile(kTruth, &error);
        QVERIFY2(gt.has_value(), qPrintable(error));
        QCOMPARE(gt->take, QStringLiteral("86_09"));
        QCOMPARE(gt->frames, 4794);
        QCOMPARE(gt->cuts, (std::vector<int>{1020, 2160, 2830, 3670}));
        QCOMPARE(gt->windows.size(), size_t(4));
        QCOMPARE(gt->segments.size(), size_t(5));
    }

    /** Detections inside the windows but far from the cuts match at every tolerance, as in score_cuts.py. */
    void aDetectionInsideItsWindowMatches()
    {
        const auto gt = GroundTruth::readFile(kTruth);
        QVERIFY(gt.has_value());
        // 880 is 140 frames (1.17 s) before 1020, inside its window 879-1044; 2870 is 40 frames after 2830 (window 2824-2879).
        const std::vector<int> dets{880, 2870};
        const MatchResult r = matchCuts(*gt, dets, 0.25);
        QCOMPARE(r.counts.matched, 2);
        QTemporaryDir dir;
        const QString det = dir.filePath(QStringLiteral("86_09.json"));
        QVERIFY(writeBytes(det, QJsonDocument(QJsonArray{880, 2870}).toJson()));
        QString why;
        const QJsonObject ref = testing::runScoreCuts({kTruth, det, QStringLiteral("--tol"), QStringLiteral("0.25")}, &why);
        if (ref.isEmpty())
            QSKIP(qPrintable(QStringLiteral("score_cuts.py not run: ") + why));
        QCOMPARE(ref.value(QStringLiteral("total")).toObject().value(QStringLiteral("matched")).toInt(), 2);
    }

    /** evaluate on 86_09 counts what score_cuts.py counts for the same detector's cuts, at each tolerance. */
    void evaluateScoresTheWindowsAsScoreCuts()
    {
        QTemporaryDir dir;
        const testing::CliRun detect = runCli({QStringLiteral("detect"), kTake, QStringLiteral("--method"), QStringLiteral("changepoint"), QStringLiteral("--json")});
        QVERIFY2(detect.exitCode == 0, detect.err.constData());
        const QString det = dir.filePath(QStringLiteral("86_09.json"));
        QVERIFY(writeBytes(det, detect.out));
        const testing::CliRun eval = runCli({QStringLiteral("evaluate"), QStringLiteral("--gt"), kTruth, kTake, QStringLiteral("--method"),
                                             QStringLiteral("changepoint"), QStringLiteral("--json")});
        QVERIFY2(eval.exitCode == 0, eval.err.constData());
        const QJsonArray pooled = QJsonDocument::fromJson(eval.out).object().value(QStringLiteral("pooled")).toArray();
        QCOMPARE(pooled.size(), 1);
        const QJsonArray scores = pooled.at(0).toObject().value(QStringLiteral("scores")).toArray();
        QVERIFY(!scores.isEmpty());
        for (const QJsonValue &v : scores) {
            const QJsonObject s = v.toObject();
            QString why;
            const QJsonObject ref = testing::runScoreCuts({kTruth, det, QStringLiteral("--tol"), QString::number(s.value(QStringLiteral("tolerance")).toDouble())}, &why);
            if (ref.isEmpty())
                QSKIP(qPrintable(QStringLiteral("score_cuts.py not run: ") + why));
            const QJsonObject total = ref.value(QStringLiteral("total")).toObject();
            QCOMPARE(s.value(QStringLiteral("matched")).toInt(), total.value(QStringLiteral("matched")).toInt());
            QCOMPARE(s.value(QStringLiteral("detected")).toInt(), total.value(QStringLiteral("detected")).toInt());
            QCOMPARE(s.value(QStringLiteral("true")).toInt(), 4);
        }
    }

    /** import-truth reads the windowed file: confirmed cuts at the four true cuts, the segments' labels. */
    void importTruthCuratesFromIt()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("copy.mocapcut"));
        QVERIFY(QFile::copy(mProject, project));
        const testing::CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), project, QStringLiteral("--gt-dir"), QFileInfo(kTruth).absolutePath()});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const testing::CliRun show = runCli({QStringLiteral("project"), QStringLiteral("show"), project});
        QCOMPARE(show.exitCode, 0);
        const QJsonObject take = QJsonDocument::fromJson(show.out).object().value(QStringLiteral("takes")).toArray().at(0).toObject();
        QStringList cuts, labels;
        for (const QJsonValue &c : take.value(QStringLiteral("cuts")).toArray())
            cuts << QString::number(c.toObject().value(QStringLiteral("frame")).toInt()) + c.toObject().value(QStringLiteral("state")).toString();
        for (const QJsonValue &c : take.value(QStringLiteral("clips")).toArray())
            labels << c.toObject().value(QStringLiteral("label")).toString();
        QCOMPARE(cuts.join(QLatin1Char(' ')), QStringLiteral("1020confirmed 2160confirmed 2830confirmed 3670confirmed"));
        QCOMPARE(labels.join(QLatin1Char(' ')), QStringLiteral("walk look_around clap stand_and_clap walk"));
    }

    void badFileExitsTwoNamingTheCut_data()
    {
        QTest::addColumn<QJsonObject>("truth");
        QTest::addColumn<QString>("message");
        QTest::newRow("window misses its cut")
            << withElement(QStringLiteral("cut_windows"), 1, [](QJsonObject &w) {
                   w[QStringLiteral("window_first")] = 2170;
                   w[QStringLiteral("window_last")] = 2200;
               })
            << QStringLiteral("86_09.json: cut 2160: window 2170\u20132200 does not contain it");
        QTest::newRow("window of no cut")
            << withElement(QStringLiteral("cut_windows"), 1, [](QJsonObject &w) { w[QStringLiteral("cut")] = 2161; })
            << QStringLiteral("86_09.json: cut 2161: window 2059\u20132169 names a cut that is not in \"cuts\"");
        QTest::newRow("overlapping segments")
            << withElement(QStringLiteral("segments"), 2, [](QJsonObject &s) { s[QStringLiteral("start")] = 2100; })
            << QStringLiteral("86_09.json: segment 3 starts at frame 2100, before the previous segment ends (2159)");
        QJsonObject unordered = realTruth();
        QJsonArray segments = unordered.value(QStringLiteral("segments")).toArray();
        const QJsonValue first = segments.at(0);
        segments[0] = segments.at(1);
        segments[1] = first;
        unordered[QStringLiteral("segments")] = segments;
        QTest::newRow("segments out of order")
            << unordered << QStringLiteral("86_09.json: segment 2 starts at frame 0, before the previous segment ends (2159)");
    }
    /** evaluate --gt, evaluate --gt-dir and project import-truth all refuse it; the project file is unchanged. */
    void badFileExitsTwoNamingTheCut()
    {
        QFETCH(QJsonObject, truth);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString gtDir = dir.filePath(QStringLiteral("gt"));
        QVERIFY(QDir().mkpath(gtDir));
        const QString broken = gtDir + QStringLiteral("/86_09.json");
        QVERIFY(writeBytes(broken, QJsonDocument(truth).toJson()));

        const QList<QStringList> verbs{
            {QStringLiteral("evaluate"), QStringLiteral("--gt"), broken, kTake},
            {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), gtDir, QStringLiteral("--take-dir"), QFileInfo(kTake).absolutePath()},
            {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), gtDir, QStringLiteral("--take-dir"), QFileInfo(kTake).absolutePath(),
             QStringLiteral("--cross-validate")},
            {QStringLiteral("project"), QStringLiteral("import-truth"), mProject, QStringLiteral("--gt-dir"), gtDir},
        };
        const QByteArray before = testing::fileBytes(mProject);
        for (const QStringList &args : verbs) {
            const testing::CliRun r = runCli(args);
            QVERIFY2(r.exitCode == 2, qPrintable(args.join(QLatin1Char(' ')) + QStringLiteral(": exit ") + QString::number(r.exitCode)));
            QVERIFY2(QString::fromUtf8(r.err).contains(message), qPrintable(args.first() + QStringLiteral(": ") + QString::fromUtf8(r.err)));
        }
        QCOMPARE(testing::fileBytes(mProject), before);
    }
};

QTEST_GUILESS_MAIN(TestGroundTruthInput)
#include "tst_groundtruthinput.moc"
