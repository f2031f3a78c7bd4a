// SPDX-License-Identifier: GPL-3.0-or-later
// Filter, extrema and the paper's swing rule on synthetic signals with known answers.
#include "analysis/detector.h"
#include "analysis/extrema.h"
#include "analysis/featureextractor.h"
#include "analysis/lowpassfilter.h"
#include "analysis/swingdetector.h"

#include <QTest>

#include <chrono>
#include <cmath>

using namespace mocapcut;

namespace {

std::vector<float> sampled(double seconds, double fps, const std::function<double(double)> &f)
{
    std::vector<float> v(static_cast<size_t>(std::lround(seconds * fps)));
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = static_cast<float>(f(double(i) / fps));
    return v;
}

/** A FeatureSignal whose Q is q (angles all equal to q / sqrt(8), smooth unless the caller changes them). */
FeatureSignal signalFromQ(const std::vector<float> &q, double frameTime)
{
    FeatureSignal s;
    s.frameCount = static_cast<int>(q.size());
    s.frameTime = frameTime;
    s.q = q;
    s.angles.resize(q.size() * kLimbBoneCount);
    for (size_t i = 0; i < q.size(); ++i)
        for (int k = 0; k < kLimbBoneCount; ++k)
            s.angles[i * kLimbBoneCount + size_t(k)] = q[i] / std::sqrt(8.0f);
    return s;
}

/** Two periodic "actions" of different amplitude: q = 2 + A sin(2 pi t), A = 1 before t = 10 s, 0.3 after. */
double twoActions(double t)
{
    return 2.0 + (t < 10.0 ? 1.0 : 0.3) * std::sin(2.0 * M_PI * t);
}

std::vector<double> candidateTimes(const DetectionOutput &out, double frameTime)
{
    std::vector<double> t;
    for (const Candidate &c : out.candidates)
        t.push_back(c.frame * frameTime);
    return t;
}

} // namespace

class TestSwingDetector : public QObject {
    Q_OBJECT
private slots:
    void extrema_data()
    {
        QTest::addColumn<std::vector<float>>("signal");
        QTest::addColumn<std::vector<int>>("indices");
        QTest::addColumn<std::vector<int>>("isMax");
        QTest::newRow("peak") << std::vector<float>{0, 1, 2, 1, 0} << std::vector<int>{2} << std::vector<int>{1};
        QTest::newRow("valley") << std::vector<float>{2, 1, 0, 1, 2} << std::vector<int>{2} << std::vector<int>{0};
        QTest::newRow("zigzag") << std::vector<float>{0, 3, 1, 4, 2, 5} << std::vector<int>{1, 2, 3, 4}
                                << std::vector<int>{1, 0, 1, 0};
        QTest::newRow("odd plateau max") << std::vector<float>{0, 1, 5, 5, 5, 1, 0} << std::vector<int>{3}
                                         << std::vector<int>{1};
        QTest::newRow("even plateau min") << std::vector<float>{3, 1, 1, 1, 1, 3} << std::vector<int>{2}
                                          << std::vector<int>{0};
        QTest::newRow("step is no extremum") << std::vector<float>{0, 0, 0, 1, 1, 1} << std::vector<int>{}
                                             << std::vector<int>{};
        QTest::newRow("terrace is no extremum") << std::vector<float>{0, 1, 2, 2, 2, 3, 4} << std::vector<int>{}
                                                << std::vector<int>{};
        QTest::newRow("ends are not extrema") << std::vector<float>{9, 1, 2, 3, 0} << std::vector<int>{1, 3}
                                              << std::vector<int>{0, 1};
        QTest::newRow("plateau at the edge") << std::vector<float>{5, 5, 5, 1, 2} << std::vector<int>{3}
                                             << std::vector<int>{0};
        QTest::newRow("constant") << std::vector<float>(10, 1.0f) << std::vector<int>{} << std::vector<int>{};
        QTest::newRow("too short") << std::vector<float>{0, 1} << std::vector<int>{} << std::vector<int>{};
    }
    void extrema()
    {
        QFETCH(std::vector<float>, signal);
        QFETCH(std::vector<int>, indices);
        QFETCH(std::vector<int>, isMax);
        std::vector<Extremum> found;
        findExtrema(signal.data(), int(signal.size()), found);
        QCOMPARE(int(found.size()), int(indices.size()));
        for (size_t i = 0; i < found.size(); ++i) {
            QCOMPARE(found[i].index, indices[i]);
            QCOMPARE(int(found[i].isMaximum), isMax[i]);
            QCOMPARE(found[i].value, signal[size_t(indices[i])]);
        }
    }

    void extremaOfSineAlternate()
    {
        // 5 periods of a sine sampled at 120 fps: 5 maxima and 5 minima, alternating, at the right times.
        const auto v = sampled(5.0, 120, [](double t) { return std::sin(2 * M_PI * t); });
        std::vector<Extremum> e;
        findExtrema(v.data(), int(v.size()), e);
        QCOMPARE(int(e.size()), 10);
        for (size_t i = 0; i < e.size(); ++i) {
            QCOMPARE(e[i].isMaximum, i % 2 == 0);
            const double expected = (0.25 + 0.5 * double(i)) * 120;
            QVERIFY2(std::abs(e[i].index - expected) <= 1.0, qPrintable(QString::number(e[i].index)));
        }
    }

    void swingRuleByHand()
    {
        // Values: start 0, max 10, min 2, max 9, min 8.5, max 9.5, min 1, max 3, end 0.
        const std::vector<float> v{0, 10, 2, 9, 8.5f, 9.5f, 1, 3, 0};
        std::vector<Extremum> e;
        findExtrema(v.data(), int(v.size()), e);
        QCOMPARE(int(e.size()), 7);
        CandidateList c;
        applySwingRule(e, 0.5, 100, c);
        // max@1: first extremum, never a candidate. min@2: 8 / 7 -> no.
        // max@3: left 7, right 0.5 -> 0.071 yes. min@4: 0.5 / 1 -> 0.5 yes (<=).
        // max@5: left 1, right 8.5 -> 0.118 yes. min@6: 8.5 / 2 -> 0.235 yes. max@7: last, never.
        QCOMPARE(int(c.size()), 4);
        QCOMPARE(c[0].frame, 103);
        QCOMPARE(c[0].kind, Candidate::Kind::Maximum);
        QCOMPARE(c[0].swingLeft, 7.0f);
        QCOMPARE(c[0].swingRight, 0.5f);
        QCOMPARE(c[0].ratio, 0.5f / 7.0f);
        QCOMPARE(c[0].param, 0.5f);
        QCOMPARE(c[0].detector, QStringLiteral("swing"));
        QCOMPARE(c[1].frame, 104);
        QCOMPARE(c[1].kind, Candidate::Kind::Minimum);
        QCOMPARE(c[1].ratio, 0.5f);
        QCOMPARE(c[2].frame, 105);
        QCOMPARE(c[2].swingRight, 8.5f);
        QCOMPARE(c[3].frame, 106);
        QCOMPARE(c[3].swingLeft, 8.5f);
        QCOMPARE(c[3].swingRight, 2.0f);

        applySwingRule(e, 1.0, 0, c);
        QCOMPARE(int(c.size()), 5); // min <= max always (all but the two end extrema)
        applySwingRule(e, 0.0, 0, c);
        QCOMPARE(int(c.size()), 0);
    }

    void filterPassesSlowSine()
    {
        // 0.05 Hz is a tenth of a 0.5 Hz cutoff: < 1 % amplitude change, no phase shift.
        const double fps = 120;
        const auto v = sampled(120.0, fps, [](double t) { return std::sin(2 * M_PI * 0.05 * t); });
        const auto y = LowPassFilter::apply(v, 1 / fps, 0.5);
        QCOMPARE(y.size(), v.size());
        const double gain = std::exp(-2 * M_PI * M_PI * std::pow(LowPassFilter::sigmaSeconds(0.5) * 0.05, 2));
        QVERIFY(gain > 0.99);
        double maxErr = 0, peak = 0;
        for (size_t i = 0; i < v.size(); ++i) {
            maxErr = std::max(maxErr, std::abs(y[i] - gain * v[i]));
            peak = std::max(peak, double(std::abs(y[i])));
        }
        QVERIFY2(maxErr < 2e-3, qPrintable(QString::number(maxErr)));
        QVERIFY(std::abs(peak - 1.0) < 0.01);
        // Zero phase: the filtered peaks are where the input peaks are.
        std::vector<Extremum> ev, ey;
        findExtrema(v.data(), int(v.size()), ev);
        findExtrema(y.data(), int(y.size()), ey);
        QCOMPARE(ey.size(), ev.size());
        for (size_t i = 0; i < ev.size(); ++i)
            QVERIFY(std::abs(ey[i].index - ev[i].index) <= 2);
    }

    void filterAttenuatesFastSine()
    {
        const double fps = 120;
        const auto v = sampled(30.0, fps, [](double t) { return std::sin(2 * M_PI * 3.0 * t); });
        const auto y = LowPassFilter::apply(v, 1 / fps, 0.5);
        double peak = 0;
        for (size_t i = 120; i + 120 < y.size(); ++i)
            peak = std::max(peak, double(std::abs(y[i])));
        QVERIFY2(peak < 0.01, qPrintable(QString::number(peak)));
    }

    void filterHalfPowerAtCutoff()
    {
        const double fps = 120;
        const auto v = sampled(60.0, fps, [](double t) { return std::sin(2 * M_PI * 1.0 * t); });
        const auto y = LowPassFilter::apply(v, 1 / fps, 1.0);
        double peak = 0;
        for (size_t i = 600; i + 600 < y.size(); ++i)
            peak = std::max(peak, double(std::abs(y[i])));
        QVERIFY2(std::abs(peak - M_SQRT1_2) < 0.02, qPrintable(QString::number(peak)));
    }

    void filterGainMatchesTheGaussian_data()
    {
        QTest::addColumn<double>("fps");
        QTest::addColumn<double>("cutoff");
        QTest::addColumn<double>("tolerance");
        // Exact sampled Gaussian (sigma <= 10 frames): the defaults at 30 and 120 fps.
        QTest::newRow("30 fps, 2 Hz") << 30.0 << 2.0 << 0.005;
        QTest::newRow("120 fps, 2 Hz") << 120.0 << 2.0 << 0.005;
        QTest::newRow("60 fps, 1 Hz") << 60.0 << 1.0 << 0.005;
        // Recursive approximation for wide kernels.
        QTest::newRow("120 fps, 0.5 Hz") << 120.0 << 0.5 << 0.04;
        QTest::newRow("240 fps, 0.5 Hz") << 240.0 << 0.5 << 0.04;
    }
    void filterGainMatchesTheGaussian()
    {
        QFETCH(double, fps);
        QFETCH(double, cutoff);
        QFETCH(double, tolerance);
        for (double rel : {0.25, 0.5, 1.0, 2.0}) {
            const double f = rel * cutoff;
            const auto v = sampled(60.0, fps, [f](double t) { return std::sin(2 * M_PI * f * t); });
            const auto y = LowPassFilter::apply(v, 1 / fps, cutoff);
            double num = 0, den = 0;
            for (size_t i = v.size() / 4; i < 3 * v.size() / 4; ++i) {
                num += double(y[i]) * v[i];
                den += double(v[i]) * v[i];
            }
            const double expected = std::exp(-std::log(2.0) / 2 * rel * rel); // 1/sqrt(2) at the cutoff
            QVERIFY2(std::abs(num / den - expected) < tolerance,
                     qPrintable(QStringLiteral("f = %1 Hz: gain %2, expected %3").arg(f).arg(num / den).arg(expected)));
        }
    }

    void filterKeepsConstantsAndRampsAtTheEdges()
    {
        std::vector<float> c(500, 3.25f);
        for (float x : LowPassFilter::apply(c, 1 / 120.0, 0.5))
            QVERIFY(std::abs(x - 3.25f) < 1e-4f);
        // Odd reflection keeps a linear trend straight up to the ends.
        std::vector<float> ramp(500);
        for (size_t i = 0; i < ramp.size(); ++i)
            ramp[i] = 0.01f * float(i);
        const auto y = LowPassFilter::apply(ramp, 1 / 120.0, 0.5);
        for (size_t i = 0; i < ramp.size(); ++i)
            QVERIFY2(std::abs(y[i] - ramp[i]) < 0.02f, qPrintable(QString::number(i)));
    }

    void filterIsFrameRateIndependent()
    {
        const auto f = [](double t) { return std::sin(2 * M_PI * 0.3 * t) + 0.5 * std::sin(2 * M_PI * 1.7 * t + 1); };
        const auto v30 = sampled(40.0, 30, f);
        const auto v120 = sampled(40.0, 120, f);
        const auto y30 = LowPassFilter::apply(v30, 1 / 30.0, 0.8);
        const auto y120 = LowPassFilter::apply(v120, 1 / 120.0, 0.8);
        double maxDiff = 0;
        for (size_t i = 0; i < y30.size(); ++i)
            maxDiff = std::max(maxDiff, double(std::abs(y30[i] - y120[i * 4])));
        // The recursive Gaussian is within ~1 % of an exact one at both rates.
        QVERIFY2(maxDiff < 0.03, qPrintable(QString::number(maxDiff)));
    }

    void filterDegenerateInputs()
    {
        QVERIFY(LowPassFilter::apply(std::vector<float>{}, 1 / 120.0, 0.5).empty());
        const std::vector<float> three{1, 5, 2};
        QCOMPARE(LowPassFilter::apply(three, 1 / 120.0, 0.5), three);
        QCOMPARE(LowPassFilter::apply(three, 1 / 120.0, 0.0), three); // cutoff 0: off
        std::vector<float> v(50);
        for (size_t i = 0; i < v.size(); ++i)
            v[i] = float(i % 7);
        QCOMPARE(LowPassFilter::apply(v, 1 / 120.0, 1000.0), v); // sigma < half a frame: off
        const auto heavy = LowPassFilter::apply(v, 1 / 120.0, 0.01); // sigma >> length: still finite
        for (float x : heavy)
            QVERIFY(std::isfinite(x));
    }

    void detectorFindsTheChangeOfAction_data()
    {
        QTest::addColumn<double>("fps");
        QTest::newRow("30 fps") << 30.0;
        QTest::newRow("120 fps") << 120.0;
    }
    void detectorFindsTheChangeOfAction()
    {
        QFETCH(double, fps);
        const FeatureSignal s = signalFromQ(sampled(20.0, fps, twoActions), 1 / fps);
        DetectionParams p;
        p.cutoffHz = 3.0; // keeps the 1 Hz cycles: this test is about the rule
        const DetectionOutput out = Detector::find(QStringLiteral("swing"))->detect(s, p);
        QCOMPARE(int(out.filtered.size()), s.frameCount);
        const auto t = candidateTimes(out, 1 / fps);
        // Exactly one candidate: the first B maximum after the amplitude drop at 10 s
        // (left swing 1.3, right 0.6, ratio 0.46). Periodic stretches give ratios ~1.
        QCOMPARE(int(t.size()), 1);
        QVERIFY2(std::abs(t[0] - 10.25) < 0.05, qPrintable(QString::number(t[0])));
        QCOMPARE(out.candidates[0].kind, Candidate::Kind::Maximum);
        QVERIFY(out.candidates[0].ratio > 0.4f && out.candidates[0].ratio < 0.5f);
        const QString why = describeCandidate(out.candidates[0], 1 / fps);
        QVERIFY2(why.startsWith(QStringLiteral("maximum; swing left 1.")), qPrintable(why));
        QVERIFY2(why.endsWith(QStringLiteral("\u2264 0.50")), qPrintable(why));
    }

    void sameMotionAt30And120FpsGivesSameTimes()
    {
        // Default parameters, a signal with several changes of rhythm and amplitude.
        const auto f = [](double t) {
            if (t < 8)
                return 1.0 + 0.8 * std::sin(2 * M_PI * 0.5 * t);
            if (t < 16)
                return 2.0 + 0.3 * std::sin(2 * M_PI * 0.25 * t);
            return 1.0 + 0.1 * t / 10 + 0.6 * std::sin(2 * M_PI * 0.4 * t);
        };
        const DetectionParams p;
        const DetectionOutput a = SwingDetector().detect(signalFromQ(sampled(30.0, 30, f), 1 / 30.0), p);
        const DetectionOutput b = SwingDetector().detect(signalFromQ(sampled(30.0, 120, f), 1 / 120.0), p);
        const auto ta = candidateTimes(a, 1 / 30.0);
        const auto tb = candidateTimes(b, 1 / 120.0);
        QVERIFY(!ta.empty());
        QCOMPARE(ta.size(), tb.size());
        for (size_t i = 0; i < ta.size(); ++i)
            QVERIFY2(std::abs(ta[i] - tb[i]) <= 2.0 / 30, qPrintable(QString("%1 vs %2").arg(ta[i]).arg(tb[i])));
    }

    void leadingReferencePoseIsSkipped()
    {
        const double fps = 120;
        FeatureSignal s = signalFromQ(sampled(20.0, fps, twoActions), 1 / fps);
        QCOMPARE(leadingReferenceFrames(s), 0);
        DetectionParams p;
        p.cutoffHz = 3.0;
        const DetectionOutput clean = SwingDetector().detect(s, p);
        // A T-pose-like frame 0: arms jump by 1.4 rad.
        for (int k = 0; k < 4; ++k)
            s.angles[size_t(k)] += 1.4f;
        s.q[0] += 2.8f;
        QCOMPARE(leadingReferenceFrames(s), 1);
        const DetectionOutput out = SwingDetector().detect(s, p);
        QCOMPARE(out.candidates.size(), clean.candidates.size());
        for (size_t i = 0; i < out.candidates.size(); ++i)
            QCOMPARE(out.candidates[i].frame, clean.candidates[i].frame);
        QCOMPARE(out.filtered.size(), clean.filtered.size());
        QCOMPARE(out.filtered[0], out.filtered[1]);
    }

    void fastRealMotionIsNotAReferencePose()
    {
        // 30 fps, big but continuous steps (0.5 rad per frame): no frame is skipped.
        FeatureSignal s = signalFromQ(sampled(5.0, 30, [](double t) { return 3 + 2 * std::sin(2 * M_PI * 2 * t); }), 1 / 30.0);
        QCOMPARE(leadingReferenceFrames(s), 0);
        // A short take and an empty one.
        FeatureSignal tiny = signalFromQ({1, 2}, 1 / 30.0);
        QCOMPARE(leadingReferenceFrames(tiny), 0);
        QVERIFY(SwingDetector().detect(FeatureSignal(), DetectionParams()).candidates.empty());
    }

    void registry()
    {
        QVERIFY(!Detector::all().empty());
        QCOMPARE(Detector::all().front()->id(), QStringLiteral("swing"));
        QVERIFY(!Detector::all().front()->displayName().isEmpty());
        QCOMPARE(Detector::find(QStringLiteral("swing")), Detector::all().front());
        QCOMPARE(Detector::find(QStringLiteral("nope")), nullptr);
    }

    void redetectionIsFastAndAllocationFree()
    {
        // Rerunning filter + extrema + rule on an hour at 120 fps stays interactive.
        const double fps = 120;
        const FeatureSignal s = signalFromQ(sampled(3600.0, fps, [](double t) {
            // a new "action" every minute: the amplitude of a 0.3 Hz cycle alternates
            return 2 + std::sin(2 * M_PI * 0.3 * t) * (int(t / 60) % 2 ? 1.0 : 0.3);
        }), 1 / fps);
        QCOMPARE(s.frameCount, 432000);
        SwingDetector d;
        DetectionOutput out;
        std::vector<Extremum> scratch;
        d.detectInto(s, DetectionParams(), out, scratch);
        const float *buffer = out.filtered.data();
        d.detectInto(s, DetectionParams(), out, scratch);
        QCOMPARE(out.filtered.data(), buffer); // reused, not reallocated
        QVERIFY(out.candidates.size() >= 59);
        for (size_t i = 1; i < out.candidates.size(); ++i)
            QVERIFY(out.candidates[i].frame > out.candidates[i - 1].frame);
    }
};

QTEST_GUILESS_MAIN(TestSwingDetector)
#include "tst_swingdetector.moc"
