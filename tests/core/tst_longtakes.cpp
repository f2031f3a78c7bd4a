// SPDX-License-Identifier: GPL-3.0-or-later
// The change-point detector on long takes: overlapping windows at the full analysis rate keep
// its accuracy at any length (measured on concatenations of the annotated takes), and a take
// shorter than one window is segmented exactly as before.
#include "analysis/changepointdetector.h"
#include "analysis/evaluation.h"
#include "concatenatedtakes.h"
#include "retrieval/labellibrary.h"

#include <QTest>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

/**
 * The lengths past one analysis window that the tests score. An hour goes through the same
 * windows (first, middle, last) and the same library steps as 16 minutes, only more of them, so
 * the sanitizer build (scripts/sanitize.sh), where the hour takes most of this test's minutes,
 * scores 16 minutes only; the normal build scores both.
 */
std::vector<double> longMinutes()
{
#ifdef MOCAPCUT_SANITIZED
    return {16.0};
#else
    return {16.0, 60.0};
#endif
}

std::vector<int> framesOf(const CandidateList &c)
{
    std::vector<int> f;
    for (const Candidate &x : c)
        f.push_back(x.frame);
    return f;
}

} // namespace

class TestLongTakes : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QCOMPARE(testing::annotatedTakes(kData).size(), size_t(3)); }

    /**
     * Takes under 2,048 samples (all of tests/data) take the one-window path: the cuts the
     * detector gave before windows existed, frame for frame.
     */
    void shortTakesUnchanged_data()
    {
        QTest::addColumn<QString>("take");
        QTest::addColumn<QString>("frames");
        QTest::newRow("13_29") << QStringLiteral("13_29") << QStringLiteral("505 1345 1897 2749 3781");
        QTest::newRow("13_30") << QStringLiteral("13_30") << QStringLiteral("253 853 1429 1969");
        QTest::newRow("14_14") << QStringLiteral("14_14") << QStringLiteral("493 1033 1633 2281 3589");
    }
    void shortTakesUnchanged()
    {
        QFETCH(QString, take);
        QFETCH(QString, frames);
        const CandidateList c = ChangePointDetector::detectCuts(testing::annotatedTakes(kData).at(take).features, ChangePointSettings());
        QStringList got;
        for (int f : framesOf(c))
            got << QString::number(f);
        QCOMPARE(got.join(QLatin1Char(' ')), frames);
    }

    /** The rotating order of make-concatenated.sh, and the cuts of its ground truth. */
    void concatenationShape()
    {
        const auto &takes = testing::annotatedTakes(kData);
        const testing::AnnotatedTake short_ = testing::concatenate(takes, testing::concatenationParts(takes, 2.7));
        QCOMPARE(short_.features.frameCount, 18829);
        QCOMPARE(short_.truth.cuts.size(), size_t(27));
        const testing::AnnotatedTake longer = testing::concatenate(takes, testing::concatenationParts(takes, 16));
        QCOMPARE(longer.features.frameCount, 117101);
        QCOMPARE(longer.truth.cuts.size(), size_t(169));
    }

    /**
     * A 16-minute and a one-hour concatenation score within 0.05 F1 (+-0.5 s) of the 2.7-minute
     * one. Before the windows (one sample per 0.47 s at 16 min) 16 min fell from 0.815 to 0.554.
     */
    void longTakesKeepAccuracy_data()
    {
        QTest::addColumn<double>("minutes");
        for (double minutes : longMinutes())
            QTest::newRow(minutes == 60.0 ? "1 h" : "16 min") << minutes;
    }
    void longTakesKeepAccuracy()
    {
        QFETCH(double, minutes);
        const auto &takes = testing::annotatedTakes(kData);
        auto f1 = [&](double length, QString *log) {
            const testing::AnnotatedTake t = testing::concatenate(takes, testing::concatenationParts(takes, length));
            const MatchCounts c = matchCuts(t.truth, framesOf(ChangePointDetector::detectCuts(t.features, ChangePointSettings())), 0.5).counts;
            *log += QStringLiteral("%1 min: %2/%3/%4 F1 %5; ").arg(length).arg(c.matched).arg(c.detected).arg(c.truth).arg(c.f1(), 0, 'f', 3);
            return c.f1();
        };
        QString log;
        const double reference = f1(2.7, &log);
        const double longer = f1(minutes, &log);
        qInfo("%s", qPrintable(log));
        QVERIFY2(reference >= 0.8, qPrintable(log));
        QVERIFY2(longer >= reference - 0.05, qPrintable(log));
    }

    /**
     * The library detector on long takes: each annotated take repeated to the length, its library
     * the other two. It matches at least as many true cuts as the change points it starts from,
     * and 16 min and 1 h stay within 0.05 F1 (+-0.5 s) of 2.6 min (2.6 min: 65/85/85, F1 0.765,
     * the change points 65/78: the split step cuts 13_30's repeated jog where the performer stops,
     * 0.9 s before the annotated join; 16 min 0.750, 1 h 0.747).
     */
    void libraryKeepsAccuracy()
    {
        const auto &takes = testing::annotatedTakes(kData);
        MatchCounts changePoints;
        auto score = [&](double minutes) {
            MatchCounts pooled;
            changePoints = {};
            for (const auto &[held, unused] : takes) {
                Q_UNUSED(unused);
                std::vector<CuratedTake> curated;
                for (const auto &[name, t] : takes) {
                    if (name == held)
                        continue;
                    CuratedTake c;
                    c.features = std::make_shared<FeatureSignal>(t.features);
                    c.directions = std::make_shared<std::vector<float>>(t.directions);
                    c.boneLengths = t.boneLengths;
                    c.clipLabels << t.truth.segments.front().label;
                    for (size_t i = 1; i < t.truth.segments.size(); ++i) {
                        c.cuts.push_back(t.truth.segments[i].start);
                        c.clipLabels << t.truth.segments[i].label;
                    }
                    curated.push_back(std::move(c));
                }
                const LabelLibrary library = LabelLibrary::build(curated);
                const testing::AnnotatedTake t = testing::concatenate(takes, testing::concatenationParts(takes, minutes, {held}));
                pooled += matchCuts(t.truth, library.propose(t.features, t.directions, t.boneLengths).cuts, 0.5).counts;
                std::vector<int> cuts;
                for (const Candidate &c : ChangePointDetector::detectCuts(t.features, ChangePointSettings()))
                    cuts.push_back(c.frame);
                changePoints += matchCuts(t.truth, cuts, 0.5).counts;
            }
            return pooled;
        };
        QString log;
        std::vector<double> f1;
        std::vector<double> lengths{2.7};
        for (double minutes : longMinutes())
            lengths.push_back(minutes);
        for (double minutes : lengths) {
            const MatchCounts c = score(minutes);
            f1.push_back(c.f1());
            log += QStringLiteral("%1 min: %2/%3/%4 F1 %5 (change points %6/%7); ")
                       .arg(minutes).arg(c.matched).arg(c.detected).arg(c.truth).arg(c.f1(), 0, 'f', 3)
                       .arg(changePoints.matched).arg(changePoints.detected);
            QVERIFY2(c.matched >= changePoints.matched, qPrintable(log));
        }
        qInfo("library, held-out take repeated: %s", qPrintable(log));
        QVERIFY2(f1[0] >= 0.7, qPrintable(log));
        for (size_t i = 1; i < f1.size(); ++i)
            QVERIFY2(f1[i] >= f1[0] - 0.05, qPrintable(log));
    }
};

QTEST_GUILESS_MAIN(TestLongTakes)
#include "tst_longtakes.moc"
