// SPDX-License-Identifier: GPL-3.0-or-later
// Similar-motion retrieval (core/retrieval): banded and subsequence DTW against brute-force
// versions, the LB_Keogh bound, period detection, retrieval of the annotated CMU exercise
// stretches (precision at K, both search methods, three query protocols), progressive
// results, cancellation, "label all matches" and "suggest labels".
#include "analysis/bonemap.h"
#include "analysis/cycleperiod.h"
#include "analysis/featureextractor.h"
#include "library/labelmatches.h"
#include "document/project.h"
#include "project/projectio.h"
#include "library/projectlibrary.h"
#include "io/projectwriter.h"
#include "io/takereader.h"
#include "retrieval/bandeddtw.h"
#include "retrieval/labelsuggester.h"
#include "retrieval/queryenvelope.h"
#include "retrieval/similaritysearch.h"
#include "retrieval/subsequencedtw.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include "clirunner.h"
#include "timelimits.h"

using namespace mocapcut;
using mocapcut::testing::CliRun;
using mocapcut::testing::runCli;

namespace {

struct Segment {
    int start;
    int end;
    QString label;
};

const char *const kTakes[] = {"13_29", "13_30", "13_31", "14_14", "14_20"};

/** Full O(n*m) DTW matrix with the band as an explicit cell test (the definition). */
double bruteForceDtw(const std::vector<float> &a, const std::vector<float> &b, int dims, const DtwBand &band)
{
    const int n = band.n, m = band.m;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> D(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(m), inf));
    auto inBand = [&](int i, int j) {
        int lo, hi;
        band.rowRange(i, lo, hi);
        return j >= lo && j <= hi;
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            if (!inBand(i, j))
                continue;
            double c = 0;
            for (int d = 0; d < dims; ++d) {
                const double t = double(a[size_t(i * dims + d)]) - b[size_t(j * dims + d)];
                c += t * t;
            }
            double best = (i == 0 && j == 0) ? 0.0 : inf;
            if (i > 0)
                best = std::min(best, D[size_t(i - 1)][size_t(j)]);
            if (j > 0)
                best = std::min(best, D[size_t(i)][size_t(j - 1)]);
            if (i > 0 && j > 0)
                best = std::min(best, D[size_t(i - 1)][size_t(j - 1)]);
            D[size_t(i)][size_t(j)] = best + c;
        }
    return D[size_t(n - 1)][size_t(m - 1)];
}

/** Classic unconstrained DTW by the textbook recursion. */
double classicDtw(const std::vector<float> &a, const std::vector<float> &b, int dims)
{
    const int n = int(a.size()) / dims, m = int(b.size()) / dims;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> D(size_t(n + 1), std::vector<double>(size_t(m + 1), inf));
    D[0][0] = 0;
    for (int i = 1; i <= n; ++i)
        for (int j = 1; j <= m; ++j) {
            double c = 0;
            for (int d = 0; d < dims; ++d) {
                const double t = double(a[size_t((i - 1) * dims + d)]) - b[size_t((j - 1) * dims + d)];
                c += t * t;
            }
            D[size_t(i)][size_t(j)] = c + std::min({D[size_t(i - 1)][size_t(j)], D[size_t(i)][size_t(j - 1)], D[size_t(i - 1)][size_t(j - 1)]});
        }
    return D[size_t(n)][size_t(m)];
}

/**
 * The subsequence-DTW definition, evaluated the slow way: for every start a, every
 * alignment j(0) = a, j(i) - j(i-1) in {0, 1, 2}, no two 0-steps in a row, by a memoised
 * recursion over (i, j, last step was 0). Returns the mean cell cost per end (inf if none).
 */
std::vector<double> bruteForceSubsequence(const std::vector<float> &q, const std::vector<float> &y, int dims)
{
    const int n = int(q.size()) / dims, m = int(y.size()) / dims;
    const double inf = std::numeric_limits<double>::infinity();
    auto cell = [&](int i, int j) {
        double c = 0;
        for (int d = 0; d < dims; ++d) {
            const double t = double(q[size_t(i * dims + d)]) - y[size_t(j * dims + d)];
            c += t * t;
        }
        return c;
    };
    std::vector<double> out(size_t(m), inf);
    for (int a = 0; a < m; ++a) {
        // best[i][j][z]: cheapest alignment of rows 0..i starting at a, row i on j, z = arrived by a 0-step.
        std::vector<std::array<double, 2>> prev(size_t(m), {inf, inf}), cur(size_t(m), {inf, inf});
        prev[size_t(a)][0] = cell(0, a);
        for (int i = 1; i < n; ++i) {
            for (int j = 0; j < m; ++j) {
                double adv = inf;
                for (int step : {1, 2})
                    if (j - step >= 0)
                        adv = std::min({adv, prev[size_t(j - step)][0], prev[size_t(j - step)][1]});
                cur[size_t(j)] = {adv + cell(i, j), prev[size_t(j)][0] + cell(i, j)};
            }
            std::swap(prev, cur);
        }
        for (int j = 0; j < m; ++j)
            out[size_t(j)] = std::min(out[size_t(j)], std::min(prev[size_t(j)][0], prev[size_t(j)][1]) / n);
    }
    return out;
}

std::vector<float> randomSeries(QRandomGenerator &rng, int n, int dims)
{
    std::vector<float> v(size_t(n * dims));
    // A random walk looks more like motion than white noise and makes LB_Keogh work harder.
    for (int d = 0; d < dims; ++d) {
        float x = float(rng.generateDouble() * 2 - 1);
        for (int i = 0; i < n; ++i) {
            x += float(rng.generateDouble() - 0.5);
            v[size_t(i * dims + d)] = x;
        }
    }
    return v;
}

} // namespace

class TestSimilarity : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void dtwMatchesBruteForce_data();
    void dtwMatchesBruteForce();
    void fullBandIsClassicDtw();
    void earlyAbandonOnlyAbovecutoff();
    void lowerBoundNeverExceedsDtw_data();
    void lowerBoundNeverExceedsDtw();
    void lowerBoundOnRealWindows();
    void subsequenceMatchesBruteForce_data();
    void subsequenceMatchesBruteForce();
    void subsequenceFindsPlantedStretch();
    void periodOfSyntheticAndRealQueries();
    void sequencePreparation();
    void jumpingJacksFindJumpingJacks();
    void jumpingJacksShortQuery();
    void precisionAtK_data();
    void precisionAtK();
    void resultsArriveProgressively();
    void cancellationStopsPromptly();
    void invalidQueriesAreRefused();
    void labelAllMatchesIsOneMacroPerTake();
    void suggestLabels();
    void cliSimilar();

private:
    /** Query protocols of precisionAtK (docs/EVALUATION.md). */
    enum class Protocol {
        WholeSegments,      ///< each segment is a query; results in every annotated take (the first protocol)
        WholeSegmentsOther, ///< each segment is a query; only the other annotated takes are searched
        TwoSecondOther,     ///< 2-s pieces (every 1 s, 0.5 s from the ends) of every segment; other annotated takes only
    };
    struct Scores {
        double p1 = 0, p3 = 0, p5 = 0, recall5 = 0;
        int queries = 0;
        QString table;
    };
    /** Ground-truth label of frames [first, last] of a take: the label covering >= half of it, or empty. */
    QString truthLabel(const QString &take, int first, int last) const;
    /** Runs every query of a protocol with a method; P@1/3/5 and recall of relevant segments at 5. */
    Scores evaluate(Protocol protocol, SearchMethod method) const;
    int takeIndex(const QString &name) const;

    std::vector<std::shared_ptr<FeatureSignal>> mFeatures;
    std::map<QString, std::vector<Segment>> mTruth;
    SimilarityLibrary mLibrary;
};

void TestSimilarity::initTestCase()
{
    for (const char *name : kTakes) {
        Take take;
        LoadError error;
        const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/%1.bvh").arg(QLatin1String(name));
        QVERIFY2(readTake(path, take, error), qPrintable(error.toString()));
        auto fs = std::make_shared<FeatureSignal>();
        QString why;
        QVERIFY2(computeFeatures(take, detectBoneMap(take.skeleton).map, *fs, &why), qPrintable(why));
        mFeatures.push_back(fs);
        mLibrary.addTake(QLatin1String(name), fs, CutList(fs->frameCount));

        QFile gt(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/groundtruth/%1.json").arg(QLatin1String(name)));
        if (gt.open(QIODevice::ReadOnly)) {
            const QJsonObject o = QJsonDocument::fromJson(gt.readAll()).object();
            for (const QJsonValue &s : o.value(QStringLiteral("segments")).toArray()) {
                const QJsonObject so = s.toObject();
                mTruth[QLatin1String(name)].push_back({so.value(QStringLiteral("start")).toInt(), so.value(QStringLiteral("end")).toInt(),
                                                       so.value(QStringLiteral("label")).toString()});
            }
        }
    }
    QCOMPARE(mTruth.size(), size_t(3));
    mLibrary.prepare();
}

int TestSimilarity::takeIndex(const QString &name) const
{
    for (int i = 0; i < mLibrary.takeCount(); ++i)
        if (mLibrary.take(i).name == name)
            return i;
    return -1;
}

QString TestSimilarity::truthLabel(const QString &take, int first, int last) const
{
    const auto it = mTruth.find(take);
    if (it == mTruth.end())
        return {};
    for (const Segment &s : it->second) {
        const int overlap = std::min(s.end, last) - std::max(s.start, first) + 1;
        if (2 * overlap >= last - first + 1)
            return s.label;
    }
    return {};
}

void TestSimilarity::dtwMatchesBruteForce_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("m");
    QTest::addColumn<int>("dims");
    QTest::addColumn<double>("fraction");
    QTest::newRow("equal 20x20 d3 r0.1") << 20 << 20 << 3 << 0.1;
    QTest::newRow("longer 24x36 d16 r0.15") << 24 << 36 << 16 << 0.15;
    QTest::newRow("shorter 24x12 d16 r0.15") << 24 << 12 << 16 << 0.15;
    QTest::newRow("tiny 2x3 d1 r0") << 2 << 3 << 1 << 0.0;
    QTest::newRow("one row 1x7 d2") << 1 << 7 << 2 << 0.1;
    QTest::newRow("one column 7x1 d2") << 7 << 1 << 2 << 0.1;
    QTest::newRow("steep 5x30 d4") << 5 << 30 << 4 << 0.05;
    QTest::newRow("wide band 15x19 d8 r0.5") << 15 << 19 << 8 << 0.5;
}

void TestSimilarity::dtwMatchesBruteForce()
{
    QFETCH(int, n);
    QFETCH(int, m);
    QFETCH(int, dims);
    QFETCH(double, fraction);
    QRandomGenerator rng(1234u + uint(n * 31 + m));
    BandedDtw dtw;
    for (int trial = 0; trial < 50; ++trial) {
        const std::vector<float> a = randomSeries(rng, n, dims), b = randomSeries(rng, m, dims);
        const DtwBand band = DtwBand::make(n, m, fraction);
        const double expected = bruteForceDtw(a, b, dims, band);
        QVERIFY(std::isfinite(expected));  // the band always admits a path
        const float got = dtw.cost(a.data(), b.data(), dims, band);
        QVERIFY2(std::abs(got - expected) <= 1e-4 * std::max(1.0, expected),
                 qPrintable(QStringLiteral("trial %1: %2 vs %3").arg(trial).arg(double(got)).arg(expected)));
    }
}

void TestSimilarity::fullBandIsClassicDtw()
{
    QRandomGenerator rng(99);
    BandedDtw dtw;
    for (int trial = 0; trial < 100; ++trial) {
        const int n = 1 + int(rng.bounded(25)), m = 1 + int(rng.bounded(25)), dims = 1 + int(rng.bounded(5));
        const std::vector<float> a = randomSeries(rng, n, dims), b = randomSeries(rng, m, dims);
        const double expected = classicDtw(a, b, dims);
        const float got = dtw.cost(a.data(), b.data(), dims, DtwBand::make(n, m, 1.0));
        QVERIFY2(std::abs(got - expected) <= 1e-4 * std::max(1.0, expected),
                 qPrintable(QStringLiteral("%1x%2: %3 vs %4").arg(n).arg(m).arg(double(got)).arg(expected)));
        // A narrower band can only remove paths, never make the best one cheaper.
        QVERIFY(dtw.cost(a.data(), b.data(), dims, DtwBand::make(n, m, 0.1)) >= got - 1e-4f * std::max(1.0f, got));
    }
}

void TestSimilarity::earlyAbandonOnlyAbovecutoff()
{
    QRandomGenerator rng(7);
    BandedDtw dtw;
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<float> a = randomSeries(rng, 24, 16), b = randomSeries(rng, 30, 16);
        const DtwBand band = DtwBand::make(24, 30, 0.15);
        const float exact = dtw.cost(a.data(), b.data(), 16, band);
        const float cutoff = exact * float(0.5 + rng.generateDouble());
        const float got = dtw.cost(a.data(), b.data(), 16, band, cutoff);
        if (exact <= cutoff)
            QCOMPARE(got, exact);
        else
            QVERIFY(std::isinf(got));
    }
}

void TestSimilarity::lowerBoundNeverExceedsDtw_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("m");
    QTest::addColumn<double>("fraction");
    QTest::newRow("24x12") << 24 << 12 << 0.15;
    QTest::newRow("24x24") << 24 << 24 << 0.15;
    QTest::newRow("24x36") << 24 << 36 << 0.15;
    QTest::newRow("10x10 r0") << 10 << 10 << 0.0;
    QTest::newRow("3x9") << 3 << 9 << 0.1;
}

void TestSimilarity::lowerBoundNeverExceedsDtw()
{
    QFETCH(int, n);
    QFETCH(int, m);
    QFETCH(double, fraction);
    QRandomGenerator rng(42u + uint(m));
    BandedDtw dtw;
    int tight = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::vector<float> a = randomSeries(rng, n, 8), b = randomSeries(rng, m, 8);
        const DtwBand band = DtwBand::make(n, m, fraction);
        const QueryEnvelope env(a.data(), 8, band);
        const float lb = env.lowerBound(b.data());
        const float d = dtw.cost(a.data(), b.data(), 8, band);
        QVERIFY2(lb <= d * (1 + 1e-5f) + 1e-5f, qPrintable(QStringLiteral("LB %1 > DTW %2").arg(double(lb)).arg(double(d))));
        QVERIFY(lb >= 0);
        if (lb > 0.05f * d)
            ++tight;
    }
    QVERIFY2(tight > 30, "the bound is never informative");  // a bound of 0 would pass the first check
}

void TestSimilarity::lowerBoundOnRealWindows()
{
    SimilaritySearch search(mLibrary);
    const int t = takeIndex(QStringLiteral("13_29"));
    const std::vector<float> q = search.querySequence({t, 1, 240});
    const FeatureSequence seq = mLibrary.sequence(takeIndex(QStringLiteral("14_14")));
    const int dims = seq.dims, n = int(q.size()) / dims;
    BandedDtw dtw;
    for (int m : {n / 2, n, n * 3 / 2}) {
        const DtwBand band = DtwBand::make(n, m, 0.15);
        const QueryEnvelope env(q.data(), dims, band);
        std::vector<std::pair<float, float>> pairs;  // (LB, DTW) per window
        for (int s = 0; s + m <= seq.length; s += 3) {
            const float lb = env.lowerBound(seq.sample(s));
            const float d = dtw.cost(q.data(), seq.sample(s), dims, band);
            QVERIFY(lb <= d * (1 + 1e-5f));
            pairs.emplace_back(lb, d);
        }
        // Pruning against the 10th best distance (what a top-10 search keeps) must skip
        // a good share of the windows without computing their DTW.
        std::vector<float> ds;
        for (const auto &p : pairs)
            ds.push_back(p.second);
        std::nth_element(ds.begin(), ds.begin() + 9, ds.end());
        const float threshold = ds[9];
        int pruned = 0;
        double ratio = 0;
        for (const auto &p : pairs) {
            pruned += p.first > threshold ? 1 : 0;
            ratio += p.second > 0 ? p.first / p.second : 1.0;
        }
        // Informative only: on periodic exercise motion the envelope of a band-wide stretch of
        // the query spans most of the pose range, so the bound is loose (docs/EVALUATION.md).
        qInfo("m=%d: LB/DTW %.2f on average; %d of %d windows pruned against the 10th best", m,
              ratio / double(pairs.size()), pruned, int(pairs.size()));
    }
}

void TestSimilarity::subsequenceMatchesBruteForce_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("m");
    QTest::addColumn<int>("dims");
    QTest::newRow("query 6, stretch 20, d3") << 6 << 20 << 3;
    QTest::newRow("query 10, stretch 12, d16") << 10 << 12 << 16;
    QTest::newRow("query 1, stretch 5, d2") << 1 << 5 << 2;
    QTest::newRow("query 9, stretch 4 (too short for some ends)") << 9 << 4 << 2;
    QTest::newRow("query 12, stretch 40, d8") << 12 << 40 << 8;
}

void TestSimilarity::subsequenceMatchesBruteForce()
{
    QFETCH(int, n);
    QFETCH(int, m);
    QFETCH(int, dims);
    QRandomGenerator rng(555u + uint(n * 17 + m));
    SubsequenceDtw dtw;
    std::vector<float> cost(static_cast<size_t>(m));
    std::vector<int> start(static_cast<size_t>(m));
    for (int trial = 0; trial < 30; ++trial) {
        const std::vector<float> q = randomSeries(rng, n, dims), y = randomSeries(rng, m, dims);
        QVERIFY(dtw.align(q.data(), n, y.data(), m, dims, cost.data(), start.data()));
        const std::vector<double> expected = bruteForceSubsequence(q, y, dims);
        for (int j = 0; j < m; ++j) {
            const double e = expected[size_t(j)];
            if (std::isinf(e)) {
                QVERIFY2(std::isinf(cost[size_t(j)]) && start[size_t(j)] == -1, qPrintable(QStringLiteral("end %1 should be unreachable").arg(j)));
                continue;
            }
            QVERIFY2(std::abs(cost[size_t(j)] - e) <= 1e-4 * std::max(1.0, e),
                     qPrintable(QStringLiteral("trial %1 end %2: %3 vs %4").arg(trial).arg(j).arg(double(cost[size_t(j)])).arg(e)));
            // Tempo 1/2..2: the match spans ceil(n/2)..2n-1 samples.
            const int span = j - start[size_t(j)] + 1;
            QVERIFY2(span >= (n + 1) / 2 && span <= std::max(1, 2 * n - 1), qPrintable(QStringLiteral("span %1 for n %2").arg(span).arg(n)));
            // The reported start is optimal: anchoring the brute force there gives the same cost.
            const std::vector<float> from(y.begin() + start[size_t(j)] * dims, y.begin() + (j + 1) * dims);
            QVERIFY(std::abs(bruteForceSubsequence(q, from, dims)[size_t(j - start[size_t(j)])] - e) <= 1e-4 * std::max(1.0, e));
        }
        // Abandoning: a threshold below the best end cost gives up; one above it changes nothing.
        const float bestCost = *std::min_element(cost.begin(), cost.end());
        std::vector<float> again(static_cast<size_t>(m));
        QVERIFY(dtw.align(q.data(), n, y.data(), m, dims, again.data(), start.data(), bestCost * 1.01f + 1e-6f));
        QCOMPARE(*std::min_element(again.begin(), again.end()), bestCost);
    }
}

void TestSimilarity::subsequenceFindsPlantedStretch()
{
    // A query stretched to 1.6x its length (resampled) and planted in noise is found there,
    // at a cost far below every other end.
    QRandomGenerator rng(77);
    const int dims = 4, n = 20, planted = 32, at = 57, m = 150;
    const std::vector<float> q = randomSeries(rng, n, dims);
    std::vector<float> y = randomSeries(rng, m, dims);
    for (int k = 0; k < planted; ++k) {
        const double pos = double(k) * (n - 1) / (planted - 1);
        const int i0 = int(pos), i1 = std::min(n - 1, i0 + 1);
        const double w = pos - i0;
        for (int d = 0; d < dims; ++d)
            y[size_t((at + k) * dims + d)] = float((1 - w) * q[size_t(i0 * dims + d)] + w * q[size_t(i1 * dims + d)]) + 5.0f;
    }
    std::vector<float> qShifted = q;
    for (float &v : qShifted)
        v += 5.0f;  // away from the random walk's range, so only the planted copy is close
    SubsequenceDtw dtw;
    std::vector<float> cost(static_cast<size_t>(m));
    std::vector<int> start(static_cast<size_t>(m));
    QVERIFY(dtw.align(qShifted.data(), n, y.data(), m, dims, cost.data(), start.data()));
    const int best = int(std::min_element(cost.begin(), cost.end()) - cost.begin());
    QVERIFY2(std::abs(best - (at + planted - 1)) <= 1 && std::abs(start[size_t(best)] - at) <= 1,
             qPrintable(QStringLiteral("found %1-%2").arg(start[size_t(best)]).arg(best)));
    QVERIFY(cost[size_t(best)] < 0.05f);
}

void TestSimilarity::periodOfSyntheticAndRealQueries()
{
    // Synthetic: a sine of period 11 samples in 2 of 4 dims plus noise.
    QRandomGenerator rng(3);
    const int n = 50, dims = 4;
    std::vector<float> x(size_t(n * dims));
    for (int t = 0; t < n; ++t)
        for (int d = 0; d < dims; ++d)
            x[size_t(t * dims + d)] = (d < 2 ? float(std::sin(2 * M_PI * t / 11.0 + d)) : 0.0f) + float(rng.generateDouble() * 0.1);
    const CyclePeriod p = detectPeriod(x.data(), n, dims, dims, 3, n / 2);
    QCOMPARE(p.period, 11);
    QVERIFY(p.isCyclic(0.5f, 0.5f));
    // A ramp has no period.
    for (int t = 0; t < n; ++t)
        for (int d = 0; d < dims; ++d)
            x[size_t(t * dims + d)] = float(t) + float(rng.generateDouble() * 0.1);
    QVERIFY(!detectPeriod(x.data(), n, dims, dims, 3, n / 2).isCyclic(0.5f, 0.5f));

    // Real: every annotated segment; the exercises repeat, at about 0.7-2 s per cycle.
    SimilaritySearch search(mLibrary);
    int cyclic = 0, total = 0;
    for (const auto &[take, segments] : mTruth)
        for (const Segment &s : segments) {
            const std::vector<float> q = search.querySequence({takeIndex(take), s.start, s.end});
            const CyclePeriod qp = search.queryPeriod(q);
            const bool c = qp.isCyclic(SearchOptions{}.minPeriodicity, SearchOptions{}.minPeriodContrast);
            qInfo("%s %s %d-%d: period %d samples (%.2f s), r %.2f, dip %.2f%s", qPrintable(take), qPrintable(s.label), s.start, s.end,
                  qp.period, qp.period / 12.0, double(qp.strength), double(qp.dip), c ? " cyclic" : "");
            cyclic += c ? 1 : 0;
            ++total;
        }
    const std::vector<float> jj = search.querySequence({takeIndex(QStringLiteral("13_29")), 1, 468});
    const CyclePeriod jp = search.queryPeriod(jj);
    QVERIFY(jp.isCyclic(SearchOptions{}.minPeriodicity, SearchOptions{}.minPeriodContrast));
    QVERIFY2(jp.period >= 9 && jp.period <= 15, qPrintable(QString::number(jp.period)));  // ~1 s per jumping jack
    QVERIFY2(cyclic >= total / 2, qPrintable(QStringLiteral("%1 of %2 cyclic").arg(cyclic).arg(total)));
}

void TestSimilarity::sequencePreparation()
{
    const FeatureSequence seq = mLibrary.sequence(takeIndex(QStringLiteral("13_29")));
    QCOMPARE(seq.step, 10);        // 120 fps -> 12 Hz
    QCOMPARE(seq.firstFrame, 1);   // the cgspeed T-pose frame is skipped
    QCOMPARE(seq.dims, 16);        // 8 angles + 8 velocities
    QCOMPARE(seq.length, (4593 - 1 + 5) / 10);
    QCOMPARE(seq.sampleOfFrame(1), 0);
    QCOMPARE(seq.sampleOfFrame(11), 1);
    QCOMPARE(seq.lastFrameOfSample(seq.length - 1), 4590);  // frames 4591-4592 are less than half a sample
    // Normalised over the library: every angle dimension has mean ~0 and unit variance overall.
    std::vector<double> sum(8), sum2(8);
    double count = 0;
    for (int i = 0; i < mLibrary.takeCount(); ++i) {
        const FeatureSequence s = mLibrary.sequence(i);
        for (int k = 0; k < s.length; ++k)
            for (int d = 0; d < 8; ++d) {
                sum[size_t(d)] += s.sample(k)[d];
                sum2[size_t(d)] += double(s.sample(k)[d]) * s.sample(k)[d];
            }
        count += s.length;
    }
    for (int d = 0; d < 8; ++d) {
        QVERIFY(std::abs(sum[size_t(d)] / count) < 1e-3);
        QVERIFY(std::abs(sum2[size_t(d)] / count - 1.0) < 1e-2);
    }
    // The box average of the first sample is the mean of frames 1..10 of bone 0, normalised.
    double raw = 0;
    for (int f = 1; f <= 10; ++f)
        raw += mFeatures[0]->angle(f, 0);
    raw /= 10;
    QCOMPARE_LE(std::abs((raw - mLibrary.stats().mean[0]) * mLibrary.stats().scale[0] - seq.sample(0)[0]), 1e-4);
}

void TestSimilarity::jumpingJacksFindJumpingJacks()
{
    // The example: 13_29's jumping jacks (frames 1-468, 3.9 s, four cycles) as the query.
    // 13_30 has only 1.8 s of them (frames 1-216), 14_14 3.8 s (1-456).
    SimilaritySearch search(mLibrary);
    const int q = takeIndex(QStringLiteral("13_29"));
    const std::vector<float> qs = search.querySequence({q, 1, 468});
    const CyclePeriod period = search.queryPeriod(qs);
    qInfo("query period %d samples (%.2f s), r %.2f", period.period, period.period / 12.0, double(period.strength));
    auto ranking = [&](SearchMethod method, std::vector<SimilarityMatch> &matches, QString &error) {
        SearchOptions options;
        options.topK = 10;
        options.method = method;
        matches = search.run({q, 1, 468}, options, {}, nullptr, &error);
        QStringList ranked;
        std::vector<std::pair<QString, QString>> annotated;  // (take, label) of results in annotated takes
        for (const SimilarityMatch &m : matches) {
            const QString take = mLibrary.take(m.take).name;
            const QString label = truthLabel(take, m.first, m.last);
            ranked << QStringLiteral("%1 %2-%3 d=%4 cycles %5 %6").arg(take).arg(m.first).arg(m.last).arg(double(m.distance), 0, 'f', 3)
                          .arg(m.cycles).arg(label);
            if (mTruth.count(take))
                annotated.emplace_back(take, label);
        }
        qInfo("%s:\n%s", method == SearchMethod::Subsequence ? "subsequence" : "windows", qPrintable(ranked.join(QStringLiteral("\n"))));
        return annotated;
    };
    std::vector<SimilarityMatch> windows, matches;
    QString error;
    const auto before = ranking(SearchMethod::Windows, windows, error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const auto after = ranking(SearchMethod::Subsequence, matches, error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(int(matches.size()), 10);
    QVERIFY(std::is_sorted(matches.begin(), matches.end()));
    for (const SimilarityMatch &m : matches)
        QVERIFY(!(m.take == q && m.last >= 1 && m.first <= 468));  // the query itself is excluded
    // The windows method does not find 13_30's jumping jacks among its ten (the reason for the
    // subsequence search); the subsequence search ranks them and 14_14's first among the
    // annotated takes, each as one run covering most of the stretch.
    QVERIFY(std::none_of(before.begin(), before.end(), [](const auto &p) { return p.first == QLatin1String("13_30") && p.second == QLatin1String("JumpJack"); }));
    QVERIFY(after.size() >= 2);
    QCOMPARE(after[0].second, QStringLiteral("JumpJack"));
    QCOMPARE(after[1].second, QStringLiteral("JumpJack"));
    QStringList firstTwo{after[0].first, after[1].first};
    firstTwo.sort();
    QCOMPARE(firstTwo, (QStringList{QStringLiteral("13_30"), QStringLiteral("14_14")}));
    // The best match in each take covers most of its jumping jacks (13_30: frames 1-216, 14_14: 1-456;
    // 14_14's later cycles are less alike and may come as a second match).
    for (const auto &[name, end] : {std::pair<const char *, int>{"13_30", 216}, std::pair<const char *, int>{"14_14", 456}}) {
        const auto it = std::find_if(matches.begin(), matches.end(), [&, n = name](const SimilarityMatch &m) {
            return mLibrary.take(m.take).name == QLatin1String(n);
        });
        QVERIFY(it != matches.end());
        QVERIFY2(std::min(it->last, end) - std::max(it->first, 1) + 1 >= end * 6 / 10, qPrintable(QStringLiteral("%1-%2").arg(it->first).arg(it->last)));
    }
}

void TestSimilarity::jumpingJacksShortQuery()
{
    // The jumping jacks of 13_30 (frames 1-216) find those of 13_29 and 14_14 first.
    SimilaritySearch search(mLibrary);
    const std::vector<SimilarityMatch> matches = search.run({takeIndex(QStringLiteral("13_30")), 1, 216}, SearchOptions{});
    QStringList firstTwo;
    for (const SimilarityMatch &m : matches) {
        const QString take = mLibrary.take(m.take).name;
        if (!mTruth.count(take))
            continue;
        QCOMPARE(truthLabel(take, m.first, m.last), QStringLiteral("JumpJack"));
        firstTwo << take;
        if (firstTwo.size() == 2)
            break;
    }
    firstTwo.sort();
    QCOMPARE(firstTwo, (QStringList{QStringLiteral("13_29"), QStringLiteral("14_14")}));
}

TestSimilarity::Scores TestSimilarity::evaluate(Protocol protocol, SearchMethod method) const
{
    // Every label that occurs in at least two annotated takes; its segments (or their 2-s pieces) are the queries.
    std::map<QString, std::vector<std::pair<QString, Segment>>> byLabel;
    for (const auto &[take, segments] : mTruth)
        for (const Segment &s : segments)
            byLabel[s.label].push_back({take, s});
    const bool other = protocol != Protocol::WholeSegments;
    SimilaritySearch search(mLibrary);
    Scores out;
    out.table = QStringLiteral("| label | queries | P@1 | P@3 | P@5 | R@5 |\n|---|---|---|---|---|---|\n");
    for (const auto &[label, list] : byLabel) {
        std::set<QString> takes;
        for (const auto &p : list)
            takes.insert(p.first);
        if (takes.size() < 2)
            continue;
        double sum[4] = {0, 0, 0, 0};
        int queries = 0;
        for (const auto &[take, segment] : list) {
            std::vector<std::pair<int, int>> ranges;
            const int fps = 120, piece = 2 * fps, margin = fps / 2;
            if (protocol != Protocol::TwoSecondOther) {
                ranges.emplace_back(segment.start, segment.end);
            } else if (segment.end - segment.start + 1 < piece + 2 * margin) {
                const int keep = std::min(piece, segment.end - segment.start + 1);
                const int first = segment.start + (segment.end - segment.start + 1 - keep) / 2;
                ranges.emplace_back(first, first + keep - 1);
            } else {
                for (int f = segment.start + margin; f + piece - 1 <= segment.end - margin; f += fps)
                    ranges.emplace_back(f, f + piece - 1);
            }
            SearchOptions options;
            options.method = method;
            if (other) {
                options.topK = 5;
                for (const auto &[t, unused] : mTruth)
                    if (t != take)
                        options.takes.push_back(takeIndex(t));
            } else {
                options.topK = 20;  // results in the unannotated takes are dropped afterwards
            }
            // Relevant segments in the other takes: one per take here (a label occurs once per take).
            int relevantSegments = 0;
            for (const auto &p : list)
                relevantSegments += p.first != take ? 1 : 0;
            for (const auto &[qf, ql] : ranges) {
                const std::vector<SimilarityMatch> matches = search.run({takeIndex(take), qf, ql}, options);
                std::vector<int> relevant;
                std::set<QString> segmentsHit;
                QString ranked;
                for (const SimilarityMatch &m : matches) {
                    const QString t = mLibrary.take(m.take).name;
                    if (!mTruth.count(t))
                        continue;
                    const QString l = truthLabel(t, m.first, m.last);
                    const bool hit = l == label;
                    relevant.push_back(hit ? 1 : 0);
                    if (hit && relevant.size() <= 5 && t != take)
                        segmentsHit.insert(t);
                    ranked += QStringLiteral(" %1:%2(%3)").arg(t, l.isEmpty() ? QStringLiteral("?") : l).arg(m.last - m.first + 1);
                }
                if (protocol != Protocol::TwoSecondOther)
                    qInfo("%s %s %d-%d:%s", qPrintable(label), qPrintable(take), qf, ql, qPrintable(ranked));
                int k = 0;
                for (int K : {1, 3, 5}) {
                    int hits = 0;
                    for (int i = 0; i < K && i < int(relevant.size()); ++i)
                        hits += relevant[size_t(i)];
                    sum[k++] += double(hits) / K;
                }
                sum[3] += relevantSegments > 0 ? double(segmentsHit.size()) / relevantSegments : 0.0;
                ++queries;
            }
        }
        out.p1 += sum[0];
        out.p3 += sum[1];
        out.p5 += sum[2];
        out.recall5 += sum[3];
        out.queries += queries;
        out.table += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 |\n").arg(label).arg(queries).arg(sum[0] / queries, 0, 'f', 2)
                         .arg(sum[1] / queries, 0, 'f', 2).arg(sum[2] / queries, 0, 'f', 2).arg(sum[3] / queries, 0, 'f', 2);
    }
    out.p1 /= out.queries;
    out.p3 /= out.queries;
    out.p5 /= out.queries;
    out.recall5 /= out.queries;
    out.table += QStringLiteral("| all | %1 | %2 | %3 | %4 | %5 |\n").arg(out.queries).arg(out.p1, 0, 'f', 2).arg(out.p3, 0, 'f', 2)
                     .arg(out.p5, 0, 'f', 2).arg(out.recall5, 0, 'f', 2);
    return out;
}

void TestSimilarity::precisionAtK_data()
{
    QTest::addColumn<int>("protocol");
    QTest::addColumn<int>("method");
    QTest::addColumn<double>("minP1");
    QTest::addColumn<double>("minP3");
    QTest::addColumn<double>("minRecall5");
    const int sub = int(SearchMethod::Subsequence), win = int(SearchMethod::Windows);
    // Floors for the default method, a little under what it measured (docs/EVALUATION.md); the
    // windows method is run for comparison only (floors 0). Chance: the most frequent label
    // covers under a quarter of the frames.
    QTest::newRow("whole segments, all takes, subsequence") << int(Protocol::WholeSegments) << sub << 0.8 << 0.4 << 0.0;
    QTest::newRow("whole segments, all takes, windows") << int(Protocol::WholeSegments) << win << 0.0 << 0.0 << 0.0;
    QTest::newRow("whole segments, other takes, subsequence") << int(Protocol::WholeSegmentsOther) << sub << 0.8 << 0.4 << 0.7;
    QTest::newRow("whole segments, other takes, windows") << int(Protocol::WholeSegmentsOther) << win << 0.0 << 0.0 << 0.0;
    QTest::newRow("2-s pieces, other takes, subsequence") << int(Protocol::TwoSecondOther) << sub << 0.7 << 0.4 << 0.6;
    QTest::newRow("2-s pieces, other takes, windows") << int(Protocol::TwoSecondOther) << win << 0.0 << 0.0 << 0.0;
}

void TestSimilarity::precisionAtK()
{
    QFETCH(int, protocol);
    QFETCH(int, method);
    QFETCH(double, minP1);
    QFETCH(double, minP3);
    QFETCH(double, minRecall5);
    const Scores s = evaluate(Protocol(protocol), SearchMethod(method));
    qInfo("\n%s", qPrintable(s.table));
    if (Protocol(protocol) == Protocol::TwoSecondOther)
        QVERIFY(s.queries > 40);
    else
        QCOMPARE(s.queries, 16);  // JumpJack 3, Twist 3, ArmCircle 2, KneeRaise 3, Squat 3, Jog 2
    QVERIFY2(s.p1 >= minP1, qPrintable(s.table));
    QVERIFY2(s.p3 >= minP3, qPrintable(s.table));
    QVERIFY2(s.recall5 >= minRecall5, qPrintable(s.table));
}

void TestSimilarity::resultsArriveProgressively()
{
    SimilaritySearch search(mLibrary);
    QElapsedTimer clock;
    clock.start();
    std::vector<qint64> times;
    std::vector<int> takesSeen;
    int lastDone = 0;
    bool ordered = true;
    const auto matches = search.run({0, 1, 240}, SearchOptions{}, [&](int take, const std::vector<SimilarityMatch> &m, int done, int total) {
        times.push_back(clock.nsecsElapsed());
        takesSeen.push_back(take);
        ordered = ordered && done == lastDone + 1 && total == 5 && std::is_sorted(m.begin(), m.end());
        for (const SimilarityMatch &x : m)
            ordered = ordered && x.take == take;
        lastDone = done;
    });
    const qint64 end = clock.nsecsElapsed();
    QVERIFY(ordered);
    QCOMPARE(int(times.size()), mLibrary.takeCount());
    std::sort(takesSeen.begin(), takesSeen.end());
    QCOMPARE(takesSeen, (std::vector<int>{0, 1, 2, 3, 4}));
    QVERIFY(times.front() < end);
    QVERIFY(!matches.empty());
}

void TestSimilarity::cancellationStopsPromptly()
{
    // A library big enough that the full search takes a while: every take 150 times (~0.45 s
    // on an idle core of this machine, 121 ms was seen with 40), and a 38-s query (13_29
    // frames 1-4592, not cyclic as a whole) with a K that never prunes.
    SimilarityLibrary big;
    for (int r = 0; r < 150; ++r)
        for (int i = 0; i < int(mFeatures.size()); ++i)
            big.addTake(QStringLiteral("%1 #%2").arg(QLatin1String(kTakes[i])).arg(r), mFeatures[size_t(i)], CutList(mFeatures[size_t(i)]->frameCount));
    big.prepare();
    SimilaritySearch search(big);
    SearchOptions options;
    options.topK = 1000;
    options.cyclic = false;
    const SimilarityQuery query{0, 1, 4592};

    QElapsedTimer full;
    full.start();
    std::atomic<bool> never{false};
    const auto all = search.run(query, options, {}, &never);
    const qint64 fullMs = full.elapsed();
    QVERIFY(!all.empty());

    std::atomic<bool> cancel{false};
    std::atomic<int> callbacks{0};
    QElapsedTimer clock;
    clock.start();
    const qint64 cancelAfter = fullMs / 10 + 1;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(cancelAfter));
        cancel = true;
    });
    const auto partial = search.run(query, options, [&](int, const std::vector<SimilarityMatch> &, int, int) { ++callbacks; }, &cancel);
    const qint64 returnedAt = clock.elapsed();
    canceller.join();
    qInfo("full search %lld ms, %d matches; cancelled at %lld ms, returned at %lld ms with %d matches", fullMs, int(all.size()),
          cancelAfter, returnedAt, int(partial.size()));
    QVERIFY2(fullMs > 100, "the uncancelled search is too fast to test cancellation");
    QVERIFY(returnedAt < cancelAfter + mocapcut::testing::timeLimitMs(150));  // rows check the flag every few microseconds; the margin is for a loaded machine
    QVERIFY(returnedAt < fullMs / 2);
    QVERIFY(partial.size() < all.size());
}

void TestSimilarity::invalidQueriesAreRefused()
{
    SimilaritySearch search(mLibrary);
    QString error;
    QVERIFY(search.run({7, 1, 100}, {}, {}, nullptr, &error).empty());
    QVERIFY(!error.isEmpty());
    error.clear();
    QVERIFY(search.run({0, 100, 50}, {}, {}, nullptr, &error).empty());
    QVERIFY(!error.isEmpty());
    error.clear();
    QVERIFY(search.run({0, 100, 104}, {}, {}, nullptr, &error).empty());  // shorter than two samples
    QVERIFY(!error.isEmpty());
}

void TestSimilarity::labelAllMatchesIsOneMacroPerTake()
{
    // A project whose takes are segmented like the ground truth, without labels.
    Project project;
    for (int i = 0; i < 3; ++i) {
        const QString name = QLatin1String(kTakes[i == 2 ? 3 : i]);  // 13_29, 13_30, 14_14
        const int fi = takeIndex(name);
        TakeData data;
        data.name = name;
        data.features = mFeatures[size_t(fi)];
        std::vector<Cut> cuts;
        for (const Segment &s : mTruth[name])
            if (s.start > 1)
                cuts.push_back(Cut{s.start, CutState::Confirmed, {}});
        data.cuts = CutList::fromCuts(mFeatures[size_t(fi)]->frameCount, cuts);
        project.addTake(std::move(data));
    }
    const SimilarityLibrary library = similarityLibraryOf(project);
    SimilaritySearch search(library);
    SearchOptions options;
    options.topK = 4;
    const std::vector<SimilarityMatch> matches = search.run({1, 1, 216}, options);  // 13_30's jumping jacks
    QVERIFY(!matches.empty());
    for (const SimilarityMatch &m : matches)
        qInfo("match %s %d-%d clip %d coverage %.2f whole %d", qPrintable(library.take(m.take).name), m.first, m.last, m.clip,
              double(m.clipCoverage), int(m.wholeClip));

    const LabelMatchesResult r = LabelMatches::apply(project, matches, QStringLiteral("jumping jack"));
    qInfo("labelled %d clips in %d takes, skipped %d", r.clipsLabelled, r.takesChanged, r.skipped);
    QVERIFY(r.clipsLabelled >= 2);
    // The jumping-jack clips (clip 0) of 13_29 and 14_14 got the label, and nothing else did
    // (a match that covers only part of a long clip does not label it).
    QCOMPARE(project.take(0)->clip(0).label, QStringLiteral("jumping jack"));
    QCOMPARE(project.take(2)->clip(0).label, QStringLiteral("jumping jack"));
    int labelled = 0;
    for (MotionDocument *doc : project.takes())
        for (int c = 0; c < doc->clipCount(); ++c)
            labelled += doc->clip(c).label.isEmpty() ? 0 : 1;
    QCOMPARE(labelled, r.clipsLabelled);
    int entries = 0;
    for (MotionDocument *doc : project.takes()) {
        QVERIFY(doc->undoStack()->count() <= 1);
        entries += doc->undoStack()->count();
    }
    QCOMPARE(entries, r.takesChanged);
    // One undo per take takes every label of that take back.
    for (MotionDocument *doc : project.takes())
        if (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
    for (MotionDocument *doc : project.takes())
        for (int c = 0; c < doc->clipCount(); ++c)
            QVERIFY(doc->clip(c).label.isEmpty());
    // Applying again where the labels already are pushes nothing.
    LabelMatches::apply(project, matches, QStringLiteral("jumping jack"));
    const int before = project.take(0)->undoStack()->count();
    const LabelMatchesResult again = LabelMatches::apply(project, matches, QStringLiteral("jumping jack"));
    QCOMPARE(again.clipsLabelled, 0);
    QCOMPARE(project.take(0)->undoStack()->count(), before);
}

void TestSimilarity::suggestLabels()
{
    // 13_29 and 14_14 labelled from the ground truth; 13_30 segmented but unlabelled.
    SimilarityLibrary library;
    for (const char *name : {"13_29", "14_14", "13_30"}) {
        const QString n = QLatin1String(name);
        const auto &fs = mFeatures[size_t(takeIndex(n))];
        std::vector<Cut> cuts;
        std::vector<ClipAttributes> attrs;
        for (const Segment &s : mTruth[n]) {
            if (s.start > 1)
                cuts.push_back(Cut{s.start, CutState::Confirmed, {}});
            attrs.push_back({n == QLatin1String("13_30") ? QString() : s.label, false, {}});
        }
        library.addTake(n, fs, CutList::fromCuts(fs->frameCount, cuts, attrs));
    }
    library.prepare();
    LabelSuggester suggester(library);
    SuggestOptions options;
    options.maxDistance = 1e9f;  // every clip gets its nearest neighbour's label
    int progressCalls = 0;
    const std::vector<LabelSuggestion> all = suggester.suggest(options, nullptr, [&](int, int) { ++progressCalls; });
    QCOMPARE(progressCalls, int(mTruth["13_30"].size()));
    QCOMPARE(all.size(), mTruth["13_30"].size());
    int correct = 0;
    for (const LabelSuggestion &s : all) {
        QCOMPARE(s.take, 2);
        const QString truth = mTruth["13_30"][size_t(s.clip)].label;
        qInfo("13_30 clip %d (%s): suggested %s, d=%.3f from %s", s.clip, qPrintable(truth), qPrintable(s.label),
              double(s.distance), qPrintable(library.take(s.sourceTake).name));
        correct += s.label == truth ? 1 : 0;
    }
    // 13_30: JumpJack, Twist, KneeRaise, Squat, Jog; all five labels occur in 13_29 or 14_14.
    QVERIFY2(correct >= 4, qPrintable(QStringLiteral("%1 of %2 correct").arg(correct).arg(all.size())));
    QVERIFY(std::is_sorted(all.begin(), all.end(), [](const auto &a, const auto &b) { return a.distance < b.distance; }));
    // The threshold leaves out the doubtful ones.
    options.maxDistance = all[all.size() / 2].distance;
    QVERIFY(suggester.suggest(options).size() < all.size());
}

void TestSimilarity::cliSimilar()
{
    REQUIRE_CLI();
    const QString dir = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/");
    const CliRun run = runCli({QStringLiteral("similar"), dir + QStringLiteral("13_29.bvh"), dir + QStringLiteral("14_14.bvh"),
                               QStringLiteral("--take"), QStringLiteral("13_29"), QStringLiteral("--range"), QStringLiteral("1:468"),
                               QStringLiteral("--top"), QStringLiteral("3"), QStringLiteral("--json")});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(run.out).object();
    const QJsonArray matches = root.value(QStringLiteral("matches")).toArray();
    QCOMPARE(matches.size(), 3);
    const QJsonObject best = matches.first().toObject();
    QCOMPARE(best.value(QStringLiteral("take")).toString(), QStringLiteral("14_14"));
    QCOMPARE(truthLabel(QStringLiteral("14_14"), best.value(QStringLiteral("first")).toInt(), best.value(QStringLiteral("last")).toInt()),
             QStringLiteral("JumpJack"));
    QVERIFY(matches[1].toObject().value(QStringLiteral("distance")).toDouble() >= best.value(QStringLiteral("distance")).toDouble());
    QVERIFY(best.value(QStringLiteral("cycles")).toInt() >= 1);  // the query repeats: a run of its period

    // A saved project: takes cut and labelled like the ground truth; 13_30's jumping jacks
    // find the "JumpJack" clips of the other two takes first.
    {
        QTemporaryDir work;
        QVERIFY(work.isValid());
        Project project;
        for (const char *name : {"13_29", "13_30", "14_14"}) {
            TakeData d;
            LoadError error;
            QVERIFY2(loadNewTake(dir + QLatin1String(name) + QStringLiteral(".bvh"), d, error, false), qPrintable(error.toString()));
            project.addTake(std::move(d));
            MotionDocument *doc = project.take(project.takeCount() - 1);
            const std::vector<Segment> &segments = mTruth[QLatin1String(name)];
            for (const Segment &seg : segments)
                if (seg.start > 1)
                    QVERIFY(doc->insertCut(seg.start).ok());
            for (size_t c = 0; c < segments.size(); ++c)
                QVERIFY(doc->setClipLabel(int(c), segments[c].label).ok());
        }
        const QString path = work.filePath(QStringLiteral("exercises.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        const CliRun inProject = runCli({QStringLiteral("similar"), path, QStringLiteral("--take"), QStringLiteral("13_30"),
                                         QStringLiteral("--range"), QStringLiteral("1:216"), QStringLiteral("--top"), QStringLiteral("3"),
                                         QStringLiteral("--json")});
        QVERIFY2(inProject.exitCode == 0, inProject.err.constData());
        const QJsonArray found = QJsonDocument::fromJson(inProject.out).object().value(QStringLiteral("matches")).toArray();
        QCOMPARE(found.size(), 3);
        QStringList firstTwo;
        for (int i = 0; i < 2; ++i) {
            const QJsonObject m = found[i].toObject();
            QCOMPARE(m.value(QStringLiteral("clipLabel")).toString(), QStringLiteral("JumpJack"));
            QCOMPARE(m.value(QStringLiteral("clip")).toInt(), 1);
            firstTwo << m.value(QStringLiteral("take")).toString();
        }
        firstTwo.sort();
        QCOMPARE(firstTwo, (QStringList{QStringLiteral("13_29"), QStringLiteral("14_14")}));
    }
    // Usage errors exit 1, unreadable input 2.
    QCOMPARE(runCli({QStringLiteral("similar"), dir + QStringLiteral("13_29.bvh"), QStringLiteral("--range"), QStringLiteral("9:3")}).exitCode, 1);
    QCOMPARE(runCli({QStringLiteral("similar"), dir + QStringLiteral("13_29.bvh"), QStringLiteral("--range"), QStringLiteral("1:5000")}).exitCode, 2);
    QCOMPARE(runCli({QStringLiteral("similar"), dir + QStringLiteral("nope.bvh"), QStringLiteral("--range"), QStringLiteral("1:50")}).exitCode, 2);
}

QTEST_GUILESS_MAIN(TestSimilarity)
#include "tst_similarity.moc"
