// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluation protocol (docs/EVALUATION.md): ground-truth reading, one-to-one nearest-first
// matching, P/R/F1/offset, edits to reach the ground truth. The matching must agree with
// the reference tool tests/tools/score_cuts.py (a verbatim copy of ../shared/tools/score_cuts.py),
// which is run through QProcess when python3 exists.
#include "analysis/detector.h"
#include "analysis/evaluation.h"
#include "clirunner.h"
#include "detectortesthelpers.h"
#include "scorecutsrunner.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using mocapcut::testing::runScoreCuts;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

QByteArray gtJson(const std::vector<int> &cuts, double fps, const std::vector<GroundTruth::Window> &windows)
{
    QJsonObject o;
    o[QStringLiteral("take")] = QStringLiteral("hand");
    o[QStringLiteral("fps")] = fps;
    QJsonArray c;
    for (int f : cuts)
        c.append(f);
    o[QStringLiteral("cuts")] = c;
    if (!windows.empty()) {
        QJsonArray w;
        for (const GroundTruth::Window &win : windows)
            w.append(QJsonObject{{QStringLiteral("cut"), win.cut},
                                 {QStringLiteral("window_first"), win.first},
                                 {QStringLiteral("window_last"), win.last}});
        o[QStringLiteral("cut_windows")] = w;
    }
    return QJsonDocument(o).toJson();
}

QByteArray detJson(const std::vector<int> &frames)
{
    QJsonArray c;
    for (int f : frames)
        c.append(QJsonObject{{QStringLiteral("frame"), f}});
    return QJsonDocument(QJsonObject{{QStringLiteral("candidates"), c}}).toJson();
}

bool writeFile(const QString &path, const QByteArray &data)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(data) == data.size();
}

void compareTotals(const MatchCounts &mine, const QJsonObject &theirs)
{
    QCOMPARE(mine.matched, theirs.value(QStringLiteral("matched")).toInt());
    QCOMPARE(mine.detected, theirs.value(QStringLiteral("detected")).toInt());
    QCOMPARE(mine.truth, theirs.value(QStringLiteral("true")).toInt());
    QVERIFY(qAbs(mine.precision() - theirs.value(QStringLiteral("precision")).toDouble()) < 1e-12);
    QVERIFY(qAbs(mine.recall() - theirs.value(QStringLiteral("recall")).toDouble()) < 1e-12);
    QVERIFY(qAbs(mine.f1() - theirs.value(QStringLiteral("f1")).toDouble()) < 1e-12);
    const QJsonValue off = theirs.value(QStringLiteral("mean_abs_offset_s"));
    if (off.isNull() || off.isUndefined())
        QVERIFY(mine.meanAbsOffsetSeconds() < 0);
    else
        QVERIFY(qAbs(mine.meanAbsOffsetSeconds() - off.toDouble()) < 1e-9);
}

} // namespace

Q_DECLARE_METATYPE(std::vector<int>)
Q_DECLARE_METATYPE(std::vector<GroundTruth::Window>)

class TestEvaluation : public QObject {
    Q_OBJECT
private slots:
    void readsRealGroundTruth()
    {
        QString error;
        const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/13_29.json"), &error);
        QVERIFY2(gt.has_value(), qPrintable(error));
        QCOMPARE(gt->take, QStringLiteral("13_29"));
        QCOMPARE(gt->fps, 120.0);
        QCOMPARE(gt->frames, 4593);
        QCOMPARE(gt->cuts, (std::vector<int>{469, 1213, 1921, 2701, 3805}));
        QVERIFY(gt->windows.empty());
    }

    void frameTimeInsteadOfFps()
    {
        const auto gt = GroundTruth::fromJson(R"({"frameTime": 0.04, "cuts": [10]})");
        QVERIFY(gt.has_value());
        QCOMPARE(gt->fps, 25.0);
    }

    void rejectsBadGroundTruth_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::newRow("not json") << QByteArray("{\"cuts\": [1,");
        QTest::newRow("array") << QByteArray("[1, 2]");
        QTest::newRow("no cuts") << QByteArray(R"({"fps": 120})");
        QTest::newRow("no fps") << QByteArray(R"({"cuts": [1]})");
        QTest::newRow("negative fps") << QByteArray(R"({"fps": -1, "cuts": [1]})");
        QTest::newRow("fractional cut") << QByteArray(R"({"fps": 120, "cuts": [1.5]})");
        QTest::newRow("string cut") << QByteArray(R"({"fps": 120, "cuts": ["12"]})");
        QTest::newRow("negative cut") << QByteArray(R"({"fps": 120, "cuts": [-3]})");
        QTest::newRow("inverted window")
            << QByteArray(R"({"fps": 120, "cuts": [5], "cut_windows": [{"cut": 5, "window_first": 9, "window_last": 2}]})");
        QTest::newRow("window beside its cut")
            << QByteArray(R"({"fps": 120, "cuts": [5], "cut_windows": [{"cut": 5, "window_first": 6, "window_last": 9}]})");
        QTest::newRow("window of no cut")
            << QByteArray(R"({"fps": 120, "cuts": [5], "cut_windows": [{"cut": 7, "window_first": 6, "window_last": 9}]})");
        QTest::newRow("two windows, one cut")
            << QByteArray(R"({"fps": 120, "cuts": [5], "cut_windows": [{"cut": 5, "window_first": 1, "window_last": 9},
                                                                      {"cut": 5, "window_first": 2, "window_last": 8}]})");
        QTest::newRow("overlapping segments")
            << QByteArray(R"({"fps": 120, "cuts": [5], "segments": [{"start": 0, "end": 5}, {"start": 5, "end": 9}]})");
        QTest::newRow("segments out of order")
            << QByteArray(R"({"fps": 120, "cuts": [5], "segments": [{"start": 5, "end": 9}, {"start": 0, "end": 4}]})");
        QTest::newRow("reversed segment") << QByteArray(R"({"fps": 120, "cuts": [5], "segments": [{"start": 9, "end": 5}]})");
    }
    void rejectsBadGroundTruth()
    {
        QFETCH(QByteArray, json);
        QString error;
        QVERIFY(!GroundTruth::fromJson(json, &error).has_value());
        QVERIFY(!error.isEmpty());
    }

    void missingFileNamesIt()
    {
        QString error;
        QVERIFY(!GroundTruth::readFile(QStringLiteral("/nonexistent/gt.json"), &error));
        QVERIFY(error.contains(QStringLiteral("/nonexistent/gt.json")));
    }

    void matching_data()
    {
        QTest::addColumn<std::vector<int>>("cuts");
        QTest::addColumn<std::vector<GroundTruth::Window>>("windows");
        QTest::addColumn<double>("fps");
        QTest::addColumn<std::vector<int>>("dets");
        QTest::addColumn<double>("tol");
        QTest::addColumn<std::vector<int>>("matchedDets"); // per true cut in cut order, -1 = unmatched
        QTest::addColumn<double>("meanOffset");

        using W = std::vector<GroundTruth::Window>;
        QTest::newRow("exact") << std::vector<int>{100, 200} << W{} << 100.0 << std::vector<int>{100, 200} << 0.5
                               << std::vector<int>{100, 200} << 0.0;
        QTest::newRow("nearest wins") << std::vector<int>{100} << W{} << 100.0 << std::vector<int>{90, 105} << 0.5
                                      << std::vector<int>{105} << 0.05;
        QTest::newRow("one det, two cuts") << std::vector<int>{100, 130} << W{} << 100.0 << std::vector<int>{120}
                                           << 0.5 << std::vector<int>{-1, 120} << 0.10;
        // Greedy, not optimal: 121<->140 (19 frames) is taken first, so 100 and 160 stay unmatched.
        QTest::newRow("greedy not optimal") << std::vector<int>{100, 140} << W{} << 100.0
                                            << std::vector<int>{121, 160} << 0.25 << std::vector<int>{-1, 121} << 0.19;
        QTest::newRow("tolerance inclusive") << std::vector<int>{100} << W{} << 100.0 << std::vector<int>{150} << 0.5
                                             << std::vector<int>{150} << 0.5;
        QTest::newRow("just outside") << std::vector<int>{100} << W{} << 100.0 << std::vector<int>{151} << 0.5
                                      << std::vector<int>{-1} << -1.0;
        QTest::newRow("duplicates count once") << std::vector<int>{100} << W{} << 100.0
                                               << std::vector<int>{100, 100, 300} << 0.5 << std::vector<int>{100} << 0.0;
        QTest::newRow("tie: lower det index") << std::vector<int>{100} << W{} << 100.0 << std::vector<int>{110, 90}
                                              << 0.5 << std::vector<int>{90} << 0.10;
        QTest::newRow("inside window") << std::vector<int>{100} << W{{100, 80, 150}} << 100.0
                                       << std::vector<int>{190} << 0.5 << std::vector<int>{190} << 0.9;
        QTest::newRow("window + other cut") << std::vector<int>{100, 300} << W{{100, 80, 150}} << 100.0
                                            << std::vector<int>{160, 290} << 0.25 << std::vector<int>{160, 290} << 0.35;
        QTest::newRow("no detections") << std::vector<int>{100, 200} << W{} << 120.0 << std::vector<int>{} << 0.5
                                       << std::vector<int>{-1, -1} << -1.0;
        QTest::newRow("no cuts") << std::vector<int>{} << W{} << 120.0 << std::vector<int>{5, 9} << 0.5
                                 << std::vector<int>{} << -1.0;
        QTest::newRow("unsorted cuts") << std::vector<int>{300, 100} << W{} << 30.0 << std::vector<int>{95, 310}
                                       << 0.5 << std::vector<int>{310, 95} << 0.25;
    }
    void matching()
    {
        QFETCH(std::vector<int>, cuts);
        QFETCH(std::vector<GroundTruth::Window>, windows);
        QFETCH(double, fps);
        QFETCH(std::vector<int>, dets);
        QFETCH(double, tol);
        QFETCH(std::vector<int>, matchedDets);
        QFETCH(double, meanOffset);
        GroundTruth gt;
        gt.fps = fps;
        gt.cuts = cuts;
        gt.windows = windows;
        const MatchResult r = matchCuts(gt, dets, tol);
        std::vector<int> got(cuts.size(), -1);
        for (const CutMatch &m : r.matches)
            for (size_t i = 0; i < cuts.size(); ++i)
                if (cuts[i] == m.truth)
                    got[i] = m.detected;
        QCOMPARE(got, matchedDets);
        int expectedMatched = 0;
        for (int d : matchedDets)
            expectedMatched += d >= 0;
        QCOMPARE(r.counts.matched, expectedMatched);
        QCOMPARE(r.counts.truth, static_cast<int>(cuts.size()));
        if (meanOffset < 0)
            QVERIFY(r.counts.meanAbsOffsetSeconds() < 0);
        else
            QVERIFY2(qAbs(r.counts.meanAbsOffsetSeconds() - meanOffset) < 1e-9,
                     qPrintable(QString::number(r.counts.meanAbsOffsetSeconds())));
        QCOMPARE(static_cast<int>(r.unmatchedTruth.size()), r.counts.truth - r.counts.matched);
        QCOMPARE(static_cast<int>(r.unmatchedDetected.size()), r.counts.detected - r.counts.matched);

        // The reference tool must say the same.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString g = dir.filePath(QStringLiteral("gt.json")), d = dir.filePath(QStringLiteral("det.json"));
        QVERIFY(writeFile(g, gtJson(cuts, fps, windows)));
        QVERIFY(writeFile(d, detJson(dets)));
        QString why;
        const QJsonObject ref = runScoreCuts({g, d, QStringLiteral("--tol"), QString::number(tol)}, &why);
        if (ref.isEmpty())
            QSKIP(qPrintable(QStringLiteral("score_cuts.py not run: ") + why));
        compareTotals(r.counts, ref.value(QStringLiteral("total")).toObject());
    }

    void precisionRecallF1()
    {
        MatchCounts c;
        c.matched = 3;
        c.detected = 4;
        c.truth = 6;
        QCOMPARE(c.precision(), 0.75);
        QCOMPARE(c.recall(), 0.5);
        QVERIFY(qAbs(c.f1() - 0.6) < 1e-12);
        MatchCounts empty;
        QCOMPARE(empty.precision(), 0.0);
        QCOMPARE(empty.f1(), 0.0);
        MatchCounts pooled = c;
        pooled += c;
        QCOMPARE(pooled.matched, 6);
        QCOMPARE(pooled.precision(), 0.75); // sum the counts, then divide
    }

    void editsToReachTheTruth()
    {
        GroundTruth gt;
        gt.fps = 100;
        gt.cuts = {100, 200, 300};
        // 100 exact (no drag), 215 is 0.15 s off (one drag), 500 matches nothing (delete), 300 is missed (insert).
        const MatchResult r = matchCuts(gt, {100, 215, 500}, 0.5);
        const EditCount fromDetector = r.editsFromCandidates(kDefaultDragToleranceSeconds);
        QCOMPARE(fromDetector.deletes, 1);
        QCOMPARE(fromDetector.inserts, 1);
        QCOMPARE(fromDetector.drags, 1);
        QCOMPARE(fromDetector.total(), 3);
        QCOMPARE(r.editsFromEmpty().inserts, 3);
        QCOMPARE(r.editsFromEmpty().total(), 3);
        // An offset of exactly the drag tolerance (10 frames = 0.1 s) needs no drag.
        const MatchResult close = matchCuts(gt, {110, 200, 300}, 0.5);
        QCOMPARE(close.editsFromCandidates(0.1).drags, 0);
        QCOMPARE(close.editsFromCandidates(0.0).drags, 1);
        QCOMPARE(close.editsFromCandidates(0.0).total(), 1);
    }

    /** Every registered detector on the annotated takes: per take and pooled, all three tolerances. */
    void agreesWithScoreCutsOnRealDetections()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QStringList takes{QStringLiteral("13_29"), QStringLiteral("13_30"), QStringLiteral("14_14")};
        std::vector<FeatureSignal> featureSignals;
        std::vector<GroundTruth> truths;
        for (const QString &t : takes) {
            FeatureSignal fs;
            QString error;
            QVERIFY2(testing::loadFeatures(kData + QStringLiteral("/cmu/bvh/") + t + QStringLiteral(".bvh"), fs, &error),
                     qPrintable(error));
            featureSignals.push_back(std::move(fs));
            auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + t + QStringLiteral(".json"), &error);
            QVERIFY2(gt.has_value(), qPrintable(error));
            truths.push_back(*gt);
        }
        for (const Detector *detector : Detector::all()) {
            const QString detDir = dir.filePath(detector->id());
            QVERIFY(QDir().mkpath(detDir));
            std::vector<std::vector<int>> dets;
            for (int i = 0; i < takes.size(); ++i) {
                DetectionParams params;
                params.method = detector->id();
                std::vector<int> frames;
                for (const Candidate &c : detector->detect(featureSignals[i], params).candidates)
                    frames.push_back(c.frame);
                QVERIFY(writeFile(detDir + QLatin1Char('/') + takes[static_cast<int>(i)] + QStringLiteral(".json"), detJson(frames)));
                dets.push_back(frames);
            }
            for (double tol : kEvaluationTolerances) {
                QString why;
                const QJsonObject ref = runScoreCuts({QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"),
                                                      QStringLiteral("--det-dir"), detDir, QStringLiteral("--tol"),
                                                      QString::number(tol)},
                                                     &why);
                if (ref.isEmpty())
                    QSKIP(qPrintable(QStringLiteral("score_cuts.py not run: ") + why));
                MatchCounts pooled;
                const QJsonArray rows = ref.value(QStringLiteral("takes")).toArray();
                QCOMPARE(rows.size(), takes.size());
                for (int i = 0; i < takes.size(); ++i) {
                    const MatchResult r = matchCuts(truths[i], dets[i], tol);
                    const QJsonObject row = rows.at(static_cast<int>(i)).toObject();
                    QCOMPARE(row.value(QStringLiteral("take")).toString(), takes[static_cast<int>(i)]);
                    QCOMPARE(r.counts.matched, row.value(QStringLiteral("matched")).toInt());
                    QCOMPARE(r.counts.detected, row.value(QStringLiteral("detected")).toInt());
                    pooled += r.counts;
                }
                compareTotals(pooled, ref.value(QStringLiteral("total")).toObject());
            }
        }
    }

    /** mocapcut-cli evaluate --json (folder mode) reports the same pooled counts as the library, and --plot writes a PNG. */
    void cliEvaluate()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString png = dir.filePath(QStringLiteral("chart.png"));
        const testing::CliRun run = testing::runCli(
            {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"), QStringLiteral("--take-dir"),
             kData + QStringLiteral("/cmu/bvh"), QStringLiteral("--method"), QStringLiteral("changepoint"), QStringLiteral("--json"),
             QStringLiteral("--plot"), png});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject out = QJsonDocument::fromJson(run.out).object();
        const QJsonArray pooled = out.value(QStringLiteral("pooled")).toArray();
        QCOMPARE(pooled.size(), 1);
        const QJsonArray scores = pooled.at(0).toObject().value(QStringLiteral("scores")).toArray();
        QCOMPARE(scores.size(), static_cast<qsizetype>(kEvaluationTolerances.size()));
        const Detector *cp = Detector::find(QStringLiteral("changepoint"));
        QVERIFY(cp);
        for (qsizetype t = 0; t < scores.size(); ++t) {
            const QJsonObject s = scores.at(t).toObject();
            const double tol = s.value(QStringLiteral("tolerance")).toDouble();
            MatchCounts expected;
            for (const char *take : {"13_29", "13_30", "14_14"}) {
                FeatureSignal fs;
                QString error;
                QVERIFY(testing::loadFeatures(kData + QStringLiteral("/cmu/bvh/") + QLatin1String(take) + QStringLiteral(".bvh"), fs, &error));
                const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + QLatin1String(take) + QStringLiteral(".json"));
                QVERIFY(gt.has_value());
                std::vector<int> frames;
                for (const Candidate &c : cp->detect(fs, DetectionParams()).candidates)
                    frames.push_back(c.frame);
                expected += matchCuts(*gt, frames, tol).counts;
            }
            QCOMPARE(s.value(QStringLiteral("matched")).toInt(), expected.matched);
            QCOMPARE(s.value(QStringLiteral("detected")).toInt(), expected.detected);
            QCOMPARE(s.value(QStringLiteral("true")).toInt(), expected.truth);
            const QJsonObject edits = s.value(QStringLiteral("editsFromEmpty")).toObject();
            QCOMPARE(edits.value(QStringLiteral("inserts")).toInt(), expected.truth);
        }
        QImage chart(png);
        QVERIFY(!chart.isNull());
        QVERIFY(chart.width() >= 800 && chart.height() >= 300);

        // Usage errors: no ground truth, unknown method.
        QCOMPARE(testing::runCli({QStringLiteral("evaluate"), kData + QStringLiteral("/cmu/bvh/13_29.bvh")}).exitCode, 1);
        QCOMPARE(testing::runCli({QStringLiteral("evaluate"), QStringLiteral("--gt"), kData + QStringLiteral("/groundtruth/13_29.json"),
                                  QStringLiteral("--method"), QStringLiteral("nonsense"), kData + QStringLiteral("/cmu/bvh/13_29.bvh")})
                     .exitCode,
                 1);
    }
};

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
