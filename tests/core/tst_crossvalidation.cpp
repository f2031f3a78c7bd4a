// Leave-one-take-out cross-validation (core/analysis/crossvalidation.h) and
// mocapcut-cli evaluate --cross-validate on the annotated CMU takes.
#include "analysis/crossvalidation.h"
#include "analysis/detector.h"
#include "detectortesthelpers.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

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
        QCOMPARE(cv.folds[0].chosen, 1);
        QCOMPARE(cv.folds[0].heldOut.matched, 0);
        QCOMPARE(cv.folds[0].heldOut.detected, 9);
        QCOMPARE(cv.folds[0].training.matched, 7);
        // Held out 1: A = 4/10 of 7, B = 3/12 of 7: A.  Held out 2: A = 9/9 of 9, B = 4/14: A, 0/6 on take 2.
        QCOMPARE(cv.folds[1].chosen, 0);
        QCOMPARE(cv.folds[2].chosen, 0);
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
        QCOMPARE(f.chosen, 0);
        QCOMPARE(f.tiedSettings, 2);
        QCOMPARE(f.heldOut.matched, 2);
        QCOMPARE(f.tiedMatched, 1.0);  // (2 + 0) / 2
        QCOMPARE(f.tiedDetected, 3.0); // (2 + 4) / 2
        // Folds 0 and 1: default (F1 1) beats other (F1 2/3) and worse; no tie.
        QCOMPARE(cv.folds[0].tiedSettings, 1);
        QCOMPARE(cv.heldOut.matched, 6);
        QCOMPARE(cv.tiedMatched, 5.0);
        QCOMPARE(cv.tiedDetected, 7.0);
        QVERIFY(std::abs(cv.tiedPrecision() - 5.0 / 7.0) < 1e-12);
        QVERIFY(std::abs(cv.tiedRecall() - 5.0 / 6.0) < 1e-12);
        QVERIFY(std::abs(cv.tiedF1() - 10.0 / 13.0) < 1e-12);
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
     * counts are what the library gives for the chosen sensitivity on that take, and the
     * ties-averaged estimate never exceeds the in-sample score at the default here.
     */
    void cliCrossValidation()
    {
#ifndef MOCAPCUT_CLI_PATH
        QSKIP("mocapcut-cli is not built");
#else
        QProcess p;
        p.start(QStringLiteral(MOCAPCUT_CLI_PATH),
                {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"), QStringLiteral("--take-dir"),
                 kData + QStringLiteral("/cmu/bvh"), QStringLiteral("--method"), QStringLiteral("changepoint"), QStringLiteral("--cross-validate"),
                 QStringLiteral("--json")});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const QJsonObject out = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        QCOMPARE(out.value(QStringLiteral("tolerance")).toDouble(), 0.5);
        const QJsonArray methods = out.value(QStringLiteral("crossValidation")).toArray();
        QCOMPARE(methods.size(), 1);
        const QJsonObject m = methods.at(0).toObject();
        QCOMPARE(m.value(QStringLiteral("method")).toString(), QStringLiteral("changepoint"));
        QCOMPARE(m.value(QStringLiteral("settings")).toInt(), 19);
        const QJsonArray folds = m.value(QStringLiteral("folds")).toArray();
        QCOMPARE(folds.size(), 3);
        const Detector *cp = Detector::find(QStringLiteral("changepoint"));
        QVERIFY(cp);
        int matched = 0, detected = 0;
        for (const QJsonValue &v : folds) {
            const QJsonObject f = v.toObject();
            const QString take = f.value(QStringLiteral("heldOut")).toString();
            const QString chosen = f.value(QStringLiteral("chosen")).toString();
            QVERIFY2(chosen.startsWith(QStringLiteral("param ")), qPrintable(chosen));
            DetectionParams params;
            params.method = cp->id();
            params.param = chosen.mid(6).toDouble();
            FeatureSignal fs;
            QString error;
            QVERIFY2(testing::loadFeatures(kData + QStringLiteral("/cmu/bvh/") + take + QStringLiteral(".bvh"), fs, &error), qPrintable(error));
            const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + take + QStringLiteral(".json"));
            QVERIFY(gt.has_value());
            std::vector<int> frames;
            for (const Candidate &c : cp->detect(fs, params).candidates)
                frames.push_back(c.frame);
            const MatchCounts expected = matchCuts(*gt, frames, 0.5).counts;
            const QJsonObject s = f.value(QStringLiteral("scores")).toObject();
            QCOMPARE(s.value(QStringLiteral("matched")).toInt(), expected.matched);
            QCOMPARE(s.value(QStringLiteral("detected")).toInt(), expected.detected);
            QCOMPARE(s.value(QStringLiteral("true")).toInt(), static_cast<int>(gt->cuts.size()));
            QVERIFY(f.value(QStringLiteral("tiedSettings")).toInt() >= 1);
            matched += expected.matched;
            detected += expected.detected;
        }
        const QJsonObject held = m.value(QStringLiteral("heldOut")).toObject();
        QCOMPARE(held.value(QStringLiteral("matched")).toInt(), matched);
        QCOMPARE(held.value(QStringLiteral("detected")).toInt(), detected);
        QCOMPARE(held.value(QStringLiteral("true")).toInt(), 14);
        const double tiedF1 = m.value(QStringLiteral("heldOutTiesAveraged")).toObject().value(QStringLiteral("f1")).toDouble();
        const double inSampleF1 = m.value(QStringLiteral("inSample")).toObject().value(QStringLiteral("f1")).toDouble();
        qInfo("changepoint: in-sample F1 %.3f, leave-one-take-out F1 (ties averaged) %.3f", inSampleF1, tiedF1);
        QVERIFY(tiedF1 > 0.0);
        QVERIFY(tiedF1 <= inSampleF1 + 1e-12);

        // Usage errors: --settings-grid alone; one take is not enough to hold one out.
        QProcess bad;
        bad.start(QStringLiteral(MOCAPCUT_CLI_PATH), {QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"),
                                                       QStringLiteral("--take-dir"), kData + QStringLiteral("/cmu/bvh"), QStringLiteral("--settings-grid")});
        QVERIFY(bad.waitForFinished(30000));
        QCOMPARE(bad.exitCode(), 1);
        QVERIFY(bad.readAllStandardError().contains("--settings-grid needs --cross-validate"));
        bad.start(QStringLiteral(MOCAPCUT_CLI_PATH), {QStringLiteral("evaluate"), QStringLiteral("--gt"), kData + QStringLiteral("/groundtruth/13_29.json"),
                                                       QStringLiteral("--cross-validate"), kData + QStringLiteral("/cmu/bvh/13_29.bvh")});
        QVERIFY(bad.waitForFinished(30000));
        QCOMPARE(bad.exitCode(), 1);
        QVERIFY(bad.readAllStandardError().contains("at least two annotated takes"));
#endif
    }
};

QTEST_GUILESS_MAIN(TestCrossValidation)
#include "tst_crossvalidation.moc"
