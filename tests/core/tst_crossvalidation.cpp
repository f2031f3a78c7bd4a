// SPDX-License-Identifier: GPL-3.0-or-later
// Leave-one-take-out cross-validation (core/analysis/crossvalidation.h) and
// mocapcut-cli evaluate --cross-validate on the annotated CMU takes.
#include "analysis/changepointdetector.h"
#include "analysis/crossvalidation.h"
#include "analysis/detector.h"
#include "clirunner.h"
#include "detectortesthelpers.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <optional>

using namespace mocapcut;

using mocapcut::testing::CliRun;
using mocapcut::testing::runCli;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

QStringList folderArgs()
{
    return {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"), QStringLiteral("--take-dir"),
            kData + QStringLiteral("/cmu/bvh")};
}

/** Features and ground truth of one annotated take. */
bool loadAnnotated(const QString &take, FeatureSignal &fs, std::optional<GroundTruth> &gt)
{
    QString error;
    if (!testing::loadFeatures(kData + QStringLiteral("/cmu/bvh/") + take + QStringLiteral(".bvh"), fs, &error))
        return false;
    gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + take + QStringLiteral(".json"));
    return gt.has_value();
}

MatchCounts counts(int matched, int detected, int truth)
{
    MatchCounts c;
    c.matched = matched;
    c.detected = detected;
    c.truth = truth;
    return c;
}

} // namespace

class TestCrossValidation : public QObject {
    Q_OBJECT

private slots:
    /** Each fold picks the best setting on the other takes; the held-out take's own score does not decide. */
    void choosesOnTheOtherTakes()
    {
        // Setting A is perfect on takes 0 and 1 and bad on take 2; B is the reverse on take 0.
        const std::vector<SettingScores> settings{
            {QStringLiteral("A"), {counts(4, 4, 4), counts(5, 5, 5), counts(0, 6, 3)}},
            {QStringLiteral("B"), {counts(0, 9, 4), counts(4, 5, 5), counts(3, 3, 3)}},
        };
        const CrossValidation cv = leaveOneTakeOut(settings);
        QCOMPARE(cv.folds.size(), size_t(3));
        // Held out 0: on takes 1+2, A = 5/11 of 8 (F1 0.53), B = 7/8 of 8 (F1 0.875): B, which scores 0/9 on take 0.
        QCOMPARE(cv.folds[0].chosen, size_t(1));
        QCOMPARE(cv.folds[0].heldOut.matched, 0);
        QCOMPARE(cv.folds[0].heldOut.detected, 9);
        QCOMPARE(cv.folds[0].training.matched, 7);
        // Held out 1: A = 4/10 of 7, B = 3/12 of 7: A.  Held out 2: A = 9/9 of 9, B = 4/14: A, 0/6 on take 2.
        QCOMPARE(cv.folds[1].chosen, size_t(0));
        QCOMPARE(cv.folds[2].chosen, size_t(0));
        QCOMPARE(cv.folds[2].heldOut.detected, 6);
        QCOMPARE(cv.heldOut.matched, 0 + 5 + 0);
        QCOMPARE(cv.heldOut.detected, 9 + 5 + 6);
        QCOMPARE(cv.heldOut.truth, 12);
        for (const HeldOutFold &f : cv.folds)
            QCOMPARE(f.tiedSettings, 1);
        QCOMPARE(cv.tiedMatched, 5.0);
        QCOMPARE(cv.tiedDetected, 20.0);
        QCOMPARE(cv.truth, 12);
    }

    /** Ties: the first-listed setting is "chosen", and the estimate averages every tied setting. */
    void tiesAreAveraged()
    {
        const std::vector<SettingScores> settings{
            {QStringLiteral("default"), {counts(2, 2, 2), counts(2, 2, 2), counts(2, 2, 2)}},
            {QStringLiteral("other"), {counts(2, 2, 2), counts(2, 2, 2), counts(0, 4, 2)}},
            {QStringLiteral("worse"), {counts(1, 3, 2), counts(1, 3, 2), counts(2, 2, 2)}},
        };
        const CrossValidation cv = leaveOneTakeOut(settings);
        const HeldOutFold &f = cv.folds[2];
        QCOMPARE(f.chosen, size_t(0));
        QCOMPARE(f.tiedSettings, 2);
        QCOMPARE(f.heldOut.matched, 2);
        QCOMPARE(f.tiedMatched, 1.0);  // (2 + 0) / 2
        QCOMPARE(f.tiedDetected, 3.0); // (2 + 4) / 2
        // Folds 0 and 1: default (F1 1) beats other (0.4) and worse (2/3); no tie.
        QCOMPARE(cv.folds[0].tiedSettings, 1);
        QCOMPARE(cv.heldOut.matched, 6);
        QCOMPARE(cv.tiedMatched, 5.0);
        QCOMPARE(cv.tiedDetected, 7.0);
        QVERIFY(std::abs(cv.tiedPrecision() - 5.0 / 7.0) < 1e-12);
        QVERIFY(std::abs(cv.tiedRecall() - 5.0 / 6.0) < 1e-12);
        QVERIFY(std::abs(cv.tiedF1() - 10.0 / 13.0) < 1e-12);
    }

    /** Equal F1 from different counts is a tie: 6/6 of 9 and 8/11 of 9 both have F1 0.8. */
    void equalFractionsTie()
    {
        const std::vector<SettingScores> settings{
            {QStringLiteral("a"), {counts(3, 3, 4), counts(3, 3, 5), counts(1, 1, 1)}},
            {QStringLiteral("b"), {counts(4, 5, 4), counts(4, 6, 5), counts(0, 1, 1)}},
        };
        const CrossValidation cv = leaveOneTakeOut(settings);
        // Held out take 2: a = 6/6 of 9, b = 8/11 of 9, both F1 = 12/15 = 16/20 = 0.8.
        QCOMPARE(cv.folds[2].tiedSettings, 2);
        QCOMPARE(cv.folds[2].chosen, size_t(0));
        QCOMPARE(cv.folds[2].tiedMatched, 0.5);
        QCOMPARE(cv.folds[2].tiedDetected, 1.0);
    }

    void needsTwoTakes()
    {
        QVERIFY(leaveOneTakeOut({}).folds.empty());
        QVERIFY(leaveOneTakeOut({{QStringLiteral("one"), {counts(1, 1, 1)}}}).folds.empty());
    }

    void gridIsOrderedAroundTheDefault()
    {
        const std::vector<double> g = sensitivityGrid(0.5);
        QCOMPARE(g.size(), size_t(19));
        QVERIFY(std::abs(g[0] - 0.5) < 1e-9);
        QVERIFY(std::abs(g[1] - 0.45) < 1e-9);
        QVERIFY(std::abs(g[2] - 0.55) < 1e-9);
        QVERIFY(std::abs(g.back() - 0.95) < 1e-9);
        const std::vector<double> low = sensitivityGrid(0.1);
        QVERIFY(std::abs(low[0] - 0.1) < 1e-9);
        QVERIFY(std::abs(low[1] - 0.05) < 1e-9);
        QVERIFY(std::abs(low[2] - 0.15) < 1e-9);
    }

    /**
     * mocapcut-cli evaluate --cross-validate on the three annotated takes: every fold's held-out
     * counts are what the library gives for the chosen sensitivity on that take, and the pooled
     * held-out counts are their sum.
     */
    void cliCrossValidation()
    {
        REQUIRE_CLI();
        const CliRun run = runCli(folderArgs() << QStringLiteral("--method") << QStringLiteral("changepoint") << QStringLiteral("--cross-validate")
                                            << QStringLiteral("--json"));
        QCOMPARE(run.exitCode, 0);
        const QJsonObject out = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(out.value(QStringLiteral("tolerance")).toDouble(), 0.5);
        const QJsonArray methods = out.value(QStringLiteral("crossValidation")).toArray();
        QCOMPARE(methods.size(), 1);
        const QJsonObject m = methods.at(0).toObject();
        QCOMPARE(m.value(QStringLiteral("method")).toString(), QStringLiteral("changepoint"));
        QCOMPARE(m.value(QStringLiteral("settings")).toInt(), 19);
        QCOMPARE(m.value(QStringLiteral("defaultValues")).toObject().value(QStringLiteral("param")).toDouble(), 0.5);
        const QJsonArray folds = m.value(QStringLiteral("folds")).toArray();
        QCOMPARE(folds.size(), 3);
        const Detector *cp = Detector::find(QStringLiteral("changepoint"));
        QVERIFY(cp);
        int matched = 0, detected = 0;
        for (const QJsonValue &v : folds) {
            const QJsonObject f = v.toObject();
            const QString take = f.value(QStringLiteral("heldOut")).toString();
            DetectionParams params;
            params.method = cp->id();
            params.param = f.value(QStringLiteral("chosenValues")).toObject().value(QStringLiteral("param")).toDouble(-1.0);
            QVERIFY2(params.param > 0.0 && params.param < 1.0, qPrintable(take));
            QCOMPARE(f.value(QStringLiteral("chosen")).toString(), QStringLiteral("param %1").arg(params.param, 0, 'f', 2));
            FeatureSignal fs;
            std::optional<GroundTruth> gt;
            QVERIFY2(loadAnnotated(take, fs, gt), qPrintable(take));
            std::vector<int> frames;
            for (const Candidate &c : cp->detect(fs, params).candidates)
                frames.push_back(c.frame);
            const MatchCounts expected = matchCuts(*gt, frames, 0.5).counts;
            const QJsonObject s = f.value(QStringLiteral("scores")).toObject();
            QCOMPARE(s.value(QStringLiteral("matched")).toInt(), expected.matched);
            QCOMPARE(s.value(QStringLiteral("detected")).toInt(), expected.detected);
            QCOMPARE(s.value(QStringLiteral("true")).toInt(), static_cast<int>(gt->cuts.size()));
            matched += expected.matched;
            detected += expected.detected;
        }
        const QJsonObject held = m.value(QStringLiteral("heldOut")).toObject();
        QCOMPARE(held.value(QStringLiteral("matched")).toInt(), matched);
        QCOMPARE(held.value(QStringLiteral("detected")).toInt(), detected);
        QCOMPARE(held.value(QStringLiteral("true")).toInt(), 14);
        qInfo("changepoint: in-sample F1 %.3f, leave-one-take-out F1 (ties averaged) %.3f",
              m.value(QStringLiteral("inSample")).toObject().value(QStringLiteral("f1")).toDouble(),
              m.value(QStringLiteral("heldOutTiesAveraged")).toObject().value(QStringLiteral("f1")).toDouble());
    }

    /**
     * --settings-grid: 512 change-point settings, the shipped ones first, and each fold's
     * chosen settings, rerun through the library, give that fold's held-out counts.
     */
    void cliSettingsGrid()
    {
        REQUIRE_CLI();
        const CliRun run = runCli(folderArgs() << QStringLiteral("--method") << QStringLiteral("changepoint") << QStringLiteral("--cross-validate")
                                            << QStringLiteral("--settings-grid") << QStringLiteral("--json"));
        QCOMPARE(run.exitCode, 0);
        const QJsonArray methods = QJsonDocument::fromJson(run.out).object().value(QStringLiteral("crossValidation")).toArray();
        QCOMPARE(methods.size(), 2);
        const QJsonObject grid = methods.at(1).toObject();
        QCOMPARE(grid.value(QStringLiteral("grid")).toString(), QStringLiteral("settings"));
        QCOMPARE(grid.value(QStringLiteral("settings")).toInt(), 512);
        const ChangePointSettings shipped;
        const QJsonObject def = grid.value(QStringLiteral("defaultValues")).toObject();
        QCOMPARE(def.value(QStringLiteral("speedSeconds")).toDouble(), shipped.velocitySeconds);
        QCOMPARE(def.value(QStringLiteral("windowSeconds")).toDouble(), shipped.windowSeconds);
        QCOMPARE(def.value(QStringLiteral("windowScales")).toInt(), shipped.windowScales);
        QCOMPARE(def.value(QStringLiteral("minSegmentSeconds")).toDouble(), shipped.minSegmentSeconds);
        QCOMPARE(def.value(QStringLiteral("penaltySeconds")).toDouble(), shipped.penaltySeconds);
        const QJsonArray folds = grid.value(QStringLiteral("folds")).toArray();
        QCOMPARE(folds.size(), 3);
        double tiedMatched = 0;
        for (const QJsonValue &v : folds) {
            const QJsonObject f = v.toObject();
            const QJsonObject values = f.value(QStringLiteral("chosenValues")).toObject();
            ChangePointSettings s;
            s.velocitySeconds = values.value(QStringLiteral("speedSeconds")).toDouble();
            s.windowSeconds = values.value(QStringLiteral("windowSeconds")).toDouble();
            s.windowScales = values.value(QStringLiteral("windowScales")).toInt();
            s.minSegmentSeconds = values.value(QStringLiteral("minSegmentSeconds")).toDouble();
            s.penaltySeconds = values.value(QStringLiteral("penaltySeconds")).toDouble();
            const QString take = f.value(QStringLiteral("heldOut")).toString();
            FeatureSignal fs;
            std::optional<GroundTruth> gt;
            QVERIFY2(loadAnnotated(take, fs, gt), qPrintable(take));
            std::vector<int> frames;
            for (const Candidate &c : ChangePointDetector::detectCuts(fs, s))
                frames.push_back(c.frame);
            const MatchCounts expected = matchCuts(*gt, frames, 0.5).counts;
            const QJsonObject sc = f.value(QStringLiteral("scores")).toObject();
            QCOMPARE(sc.value(QStringLiteral("matched")).toInt(), expected.matched);
            QCOMPARE(sc.value(QStringLiteral("detected")).toInt(), expected.detected);
            const double tm = f.value(QStringLiteral("tiedMatched")).toDouble();
            QVERIFY(tm >= 0.0 && tm <= static_cast<double>(gt->cuts.size()));
            tiedMatched += tm;
        }
        const QJsonObject tied = grid.value(QStringLiteral("heldOutTiesAveraged")).toObject();
        QVERIFY(std::abs(tied.value(QStringLiteral("matched")).toDouble() - tiedMatched) < 1e-9);
        qInfo("changepoint settings grid: leave-one-take-out P %.3f R %.3f F1 %.3f (ties averaged)",
              tied.value(QStringLiteral("precision")).toDouble(), tied.value(QStringLiteral("recall")).toDouble(),
              tied.value(QStringLiteral("f1")).toDouble());
    }

    /** Usage and input errors say what is wrong and run no folds. */
    void cliErrors()
    {
        REQUIRE_CLI();
        CliRun r = runCli(folderArgs() << QStringLiteral("--settings-grid"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--settings-grid needs --cross-validate"), r.err.constData());
        r = runCli(folderArgs() << QStringLiteral("--cross-validate") << QStringLiteral("--settings-grid") << QStringLiteral("--method")
                             << QStringLiteral("ppca"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--settings-grid is for the change-point detector"), r.err.constData());
        r = runCli({QStringLiteral("evaluate"), QStringLiteral("--gt"), kData + QStringLiteral("/groundtruth/13_29.json"),
                    QStringLiteral("--cross-validate"), kData + QStringLiteral("/cmu/bvh/13_29.bvh")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("at least two annotated takes"), r.err.constData());
        // A broken ground-truth file in the folder stops the run instead of folding over fewer takes.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const char *t : {"13_29", "13_30"})
            QVERIFY(QFile::copy(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"),
                                dir.filePath(QLatin1String(t) + QStringLiteral(".json"))));
        QFile broken(dir.filePath(QStringLiteral("14_14.json")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{\"take\": \"14_14\", \"fps\": 120, \"cuts\": [12, \"x\"]}");
        broken.close();
        r = runCli({QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), dir.path(), QStringLiteral("--take-dir"), kData + QStringLiteral("/cmu/bvh"),
                    QStringLiteral("--cross-validate"), QStringLiteral("--method"), QStringLiteral("changepoint")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("14_14.json"), r.err.constData());
        QVERIFY2(r.out.isEmpty(), r.out.constData());
    }
};

QTEST_GUILESS_MAIN(TestCrossValidation)
#include "tst_crossvalidation.moc"
