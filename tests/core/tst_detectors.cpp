// SPDX-License-Identifier: GPL-3.0-or-later
// PCA-SVD and PPCA (Barbic et al. 2004) and the kernel change-point detector: synthetic signals with
// a known change, frame-rate independence, and floors on the real annotated CMU takes
// that the fixed defaults reach (docs/EVALUATION.md has the full table).
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/evaluation.h"
#include "analysis/pcasvddetector.h"
#include "analysis/ppcadetector.h"
#include "detectortesthelpers.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>

using namespace mocapcut;
using mocapcut::testing::armsThenLegs;
using mocapcut::testing::syntheticSignal;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

std::vector<int> framesOf(const CandidateList &c)
{
    std::vector<int> f;
    for (const Candidate &x : c)
        f.push_back(x.frame);
    return f;
}

QString framesText(const CandidateList &c)
{
    QStringList s;
    for (const Candidate &x : c)
        s << QString::number(x.frame);
    return s.join(QLatin1Char(' '));
}

/** Feature signals of the five cgspeed CMU takes, loaded once. */
const std::map<QString, FeatureSignal> &cmuTakes()
{
    static const std::map<QString, FeatureSignal> takes = [] {
        std::map<QString, FeatureSignal> m;
        for (const char *t : {"13_29", "13_30", "13_31", "14_14", "14_20"}) {
            FeatureSignal fs;
            QString error;
            if (testing::loadFeatures(kData + QStringLiteral("/cmu/bvh/") + QLatin1String(t) + QStringLiteral(".bvh"), fs, &error))
                m[QLatin1String(t)] = std::move(fs);
            else
                qWarning("%s", qPrintable(error));
        }
        return m;
    }();
    return takes;
}

} // namespace

class TestDetectors : public QObject {
    Q_OBJECT
private slots:
    void registered()
    {
        QVERIFY(Detector::find(QStringLiteral("ppca")) != nullptr);
        QVERIFY(Detector::find(QStringLiteral("changepoint")) != nullptr);
        QVERIFY(Detector::find(QStringLiteral("pcasvd")) != nullptr);
        QCOMPARE(Detector::all().front()->id(), QStringLiteral("swing")); // the paper's rule stays first
        for (const Detector *d : Detector::all())
            QVERIFY(!d->displayName().isEmpty());
    }

    void knownChange_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("fps");
        for (const char *m : {"changepoint", "ppca", "pcasvd"})
            for (double fps : {120.0, 30.0})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2 fps").arg(QLatin1String(m)).arg(fps)))
                    << QString::fromLatin1(m) << fps;
    }
    /** Arms swinging for 12 s, then legs for 12 s: exactly one cut, within 0.5 s of 12 s, at any frame rate. */
    void knownChange()
    {
        QFETCH(QString, method);
        QFETCH(double, fps);
        // 0.01 rad (0.6 degree) of sensor noise, about what optical capture gives.
        const FeatureSignal s = syntheticSignal(24.0, fps, [](double t, int b) { return armsThenLegs(t, b, 12.0); }, 0.01);
        const Detector *d = Detector::find(method);
        QVERIFY(d);
        DetectionParams params;
        params.method = method;
        const DetectionOutput out = d->detect(s, params);
        QCOMPARE(static_cast<int>(out.filtered.size()), s.frameCount);
        // The change-point detector gives exactly the one cut. PPCA finds the change too, but
        // may over-segment the periodic action after it: its model restarts at the cut with
        // less than one leg cycle (a known weakness of the method, kept faithful here).
        // PCA-SVD also cuts inside the first action: when the r axes explain the swing, the
        // growth of its projection error is sensor noise only, whose spread over 1 s is small,
        // so a 3-sigma excursion of noise passes for a new behaviour (the method's weakness on
        // clean periodic data; on real takes it over-segments likewise, see EVALUATION.md).
        if (method == QLatin1String("changepoint"))
            QVERIFY2(out.candidates.size() == 1, qPrintable(framesText(out.candidates)));
        QVERIFY2(!out.candidates.empty(), qPrintable(framesText(out.candidates)));
        auto atChange = std::find_if(out.candidates.begin(), out.candidates.end(),
                                     [&](const Candidate &x) { return std::abs(x.frame / fps - 12.0) <= 0.5; });
        QVERIFY2(atChange != out.candidates.end(), qPrintable(framesText(out.candidates)));
        if (method != QLatin1String("pcasvd"))
            QVERIFY2(atChange == out.candidates.begin(), qPrintable(framesText(out.candidates))); // nothing before the change
        const Candidate &c = *atChange;
        QCOMPARE(c.kind, Candidate::Kind::Score);
        QCOMPARE(c.detector, method);
        QVERIFY(c.score > 0);
        QVERIFY(c.ratio >= 1.0f); // the evidence exceeds what the rule asks for
        QVERIFY(!describeCandidate(c, s.frameTime).isEmpty());
    }

    /** One exercise all along (with slow drift in amplitude): the change-point detector proposes nothing. */
    void stationaryGivesNoCut()
    {
        const FeatureSignal s = syntheticSignal(30.0, 120.0, [](double t, int b) {
            return 1.5 + (0.6 + 0.05 * std::sin(2 * M_PI * t / 30.0)) * std::sin(2 * M_PI * 0.8 * t + 0.4 * b);
        });
        DetectionParams params;
        const CandidateList c = ChangePointDetector().detect(s, params).candidates;
        QVERIFY2(c.empty(), qPrintable(framesText(c)));
    }

    void constantAndTinySignals()
    {
        const FeatureSignal still = syntheticSignal(10.0, 120.0, [](double, int b) { return 1.0 + 0.1 * b; });
        const FeatureSignal tiny = syntheticSignal(0.5, 120.0, [](double t, int) { return t; });
        FeatureSignal empty;
        for (const Detector *d : Detector::all()) {
            DetectionParams params;
            QVERIFY2(d->detect(still, params).candidates.empty(), qPrintable(d->id()));
            QVERIFY2(d->detect(tiny, params).candidates.empty(), qPrintable(d->id()));
            QVERIFY2(d->detect(empty, params).candidates.empty(), qPrintable(d->id()));
        }
    }

    /** The sensitivity param moves the penalty (changepoint) and the rise (PPCA) the documented way. */
    void paramMapping()
    {
        DetectionParams p;
        QCOMPARE(ChangePointDetector::settingsFor(p).penaltySeconds, ChangePointSettings().penaltySeconds);
        QCOMPARE(PpcaDetector::settingsFor(p).riseFraction, 0.1);
        QCOMPARE(PcaSvdDetector::settingsFor(p).kSigma, 3.0); // Barbic et al.'s k_sigma at the default
        p.param = 1.0;
        QCOMPARE(PcaSvdDetector::settingsFor(p).kSigma, 0.0);
        QVERIFY(ChangePointDetector::settingsFor(p).penaltySeconds < ChangePointSettings().penaltySeconds);
        QCOMPARE(PpcaDetector::settingsFor(p).riseFraction, 0.0);
        p.minGapSeconds = 3.0;
        QCOMPARE(ChangePointDetector::settingsFor(p).minSegmentSeconds, 3.0);
        // More sensitive = at least as many cuts on a real take.
        const FeatureSignal &s = cmuTakes().at(QStringLiteral("13_29"));
        DetectionParams lo, hi;
        lo.param = 0.2;
        hi.param = 0.8;
        const ChangePointDetector cp;
        QVERIFY(cp.detect(s, lo).candidates.size() <= cp.detect(s, hi).candidates.size());
    }

    /** The cgspeed T-pose at frame 0 is never proposed, by any detector, on any of the five takes. */
    void noCutAtReferenceFrame()
    {
        QCOMPARE(static_cast<int>(cmuTakes().size()), 5);
        for (const auto &[take, signal] : cmuTakes()) {
            for (const Detector *d : Detector::all()) {
                DetectionParams params;
                params.method = d->id();
                for (const Candidate &c : d->detect(signal, params).candidates)
                    QVERIFY2(c.frame * signal.frameTime >= 0.5,
                             qPrintable(QStringLiteral("%1 %2: cut at frame %3").arg(take, d->id()).arg(c.frame)));
            }
        }
    }

    /** Plausible counts on the two un-annotated takes (25 s and 39 s of 5-7 exercises). */
    void plausibleCountsOnUnannotatedTakes()
    {
        const ChangePointDetector cp;
        for (const char *t : {"13_31", "14_20"}) {
            const FeatureSignal &s = cmuTakes().at(QLatin1String(t));
            const CandidateList c = cp.detect(s, DetectionParams()).candidates;
            QVERIFY2(c.size() >= 3 && c.size() <= 8, qPrintable(framesText(c)));
            for (size_t i = 1; i < c.size(); ++i)
                QVERIFY((c[i].frame - c[i - 1].frame) * s.frameTime >= ChangePointSettings().minSegmentSeconds - 1e-9);
        }
    }

    /**
     * One action repeated (a real 4.4-s cgspeed walk, ~4 strides; the other walks in
     * tests/data are under 3 s, shorter than two minimum clips): neither the change-point
     * detector nor PCA-SVD splits it. (PPCA does cut it once; that is not asserted.)
     */
    void realWalkIsNotSplit_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("cgspeed 12_01 walk") << QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh");
    }
    void realWalkIsNotSplit()
    {
        QFETCH(QString, file);
        FeatureSignal s;
        QString error;
        QVERIFY2(testing::loadFeatures(kData + QLatin1Char('/') + file, s, &error), qPrintable(error));
        QVERIFY(s.frameCount * s.frameTime >= 4.0); // long enough for either detector to cut
        for (const char *m : {"changepoint", "pcasvd"}) {
            DetectionParams params;
            params.method = QLatin1String(m);
            const CandidateList c = Detector::find(params.method)->detect(s, params).candidates;
            QVERIFY2(c.empty(), qPrintable(QStringLiteral("%1: %2").arg(params.method, framesText(c))));
        }
    }

    /**
     * Pooled P/R at +-0.5 s on the three annotated takes with the fixed defaults.
     * Floors are what the defaults reach today (changepoint 13/14 matched of 14 true,
     * PPCA 8/13): a regression fails, an improvement needs the floor raised.
     */
    void accuracyFloors_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("minPrecision");
        QTest::addColumn<double>("minRecall");
        QTest::newRow("changepoint") << QStringLiteral("changepoint") << 0.92 << 0.92;
        QTest::newRow("ppca") << QStringLiteral("ppca") << 0.6 << 0.55;
        QTest::newRow("pcasvd") << QStringLiteral("pcasvd") << 0.3 << 0.4;
        // The swing rule belongs to the analysis code and has its own tests; only a loose sanity floor here.
        QTest::newRow("swing") << QStringLiteral("swing") << 0.05 << 0.5;
    }
    void accuracyFloors()
    {
        QFETCH(QString, method);
        QFETCH(double, minPrecision);
        QFETCH(double, minRecall);
        const Detector *d = Detector::find(method);
        QVERIFY(d);
        MatchCounts pooled;
        QStringList log;
        for (const char *t : {"13_29", "13_30", "14_14"}) {
            QString error;
            const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"), &error);
            QVERIFY2(gt.has_value(), qPrintable(error));
            DetectionParams params;
            params.method = method;
            const CandidateList c = d->detect(cmuTakes().at(QLatin1String(t)), params).candidates;
            const MatchResult r = matchCuts(*gt, framesOf(c), 0.5);
            pooled += r.counts;
            log << QStringLiteral("%1: %2").arg(QLatin1String(t), framesText(c));
        }
        const QString msg = QStringLiteral("P %1 R %2 (%3/%4/%5); %6")
                                .arg(pooled.precision(), 0, 'f', 3)
                                .arg(pooled.recall(), 0, 'f', 3)
                                .arg(pooled.matched)
                                .arg(pooled.detected)
                                .arg(pooled.truth)
                                .arg(log.join(QStringLiteral("; ")));
        qInfo("%s %s", qPrintable(method), qPrintable(msg));
        QVERIFY2(pooled.precision() >= minPrecision, qPrintable(msg));
        QVERIFY2(pooled.recall() >= minRecall, qPrintable(msg));
    }

    /** Evidence: every change-point cut saves more than the penalty, and the DP keeps clips >= the minimum. */
    void changePointEvidence()
    {
        const FeatureSignal &s = cmuTakes().at(QStringLiteral("14_14"));
        const CandidateList c = ChangePointDetector().detect(s, DetectionParams()).candidates;
        QVERIFY(!c.empty());
        for (const Candidate &x : c) {
            QVERIFY(x.ratio >= 1.0f);
            QVERIFY(x.score > 0.0f && x.score <= 2.0f); // MMD^2 of a bounded kernel
            QCOMPARE(x.param, static_cast<float>(ChangePointSettings().penaltySeconds));
            QVERIFY(describeCandidate(x, s.frameTime).contains(QStringLiteral("MMD")));
        }
    }

    /**
     * PCA-SVD on real data: every cut is past mean + 3 sigma of the error derivative, and a
     * segment is never shorter than the first window + lag + history (2 + 0.5 + 1 s) it needs
     * before it can cut.
     */
    void pcaSvdEvidence()
    {
        const PcaSvdSettings settings;
        const double minSegment = settings.initialSeconds + settings.lagSeconds + settings.historySeconds;
        for (const char *t : {"13_29", "14_14"}) {
            const FeatureSignal &s = cmuTakes().at(QLatin1String(t));
            const CandidateList c = PcaSvdDetector().detect(s, DetectionParams()).candidates;
            QVERIFY2(c.size() >= 3, qPrintable(framesText(c)));
            int previous = 1; // after the T-pose frame
            for (const Candidate &x : c) {
                QVERIFY(x.ratio > 1.0f);
                QCOMPARE(x.param, 3.0f);
                QVERIFY((x.frame - previous) * s.frameTime >= minSegment - s.frameTime);
                QVERIFY(describeCandidate(x, s.frameTime).contains(QStringLiteral("PCA-SVD")));
                previous = x.frame;
            }
        }
    }

    /**
     * The multi-scale option (windows 1.25, 2.5 and 5 s averaged): one cut on the synthetic
     * change, and on the annotated takes what docs/EVALUATION.md reports for it
     * (pooled 9 of 14 within +-0.25 s, 12 of 14 within +-0.5 s).
     */
    void multiScaleOption()
    {
        ChangePointSettings settings;
        settings.windowScales = 3;
        const FeatureSignal synthetic = syntheticSignal(24.0, 120.0, [](double t, int b) { return armsThenLegs(t, b, 12.0); }, 0.01);
        const CandidateList one = ChangePointDetector::detectCuts(synthetic, settings);
        QVERIFY2(one.size() == 1, qPrintable(framesText(one)));
        QVERIFY(std::abs(one.front().frame * synthetic.frameTime - 12.0) <= 0.25);
        MatchCounts tight, headline;
        QStringList log;
        for (const char *t : {"13_29", "13_30", "14_14"}) {
            QString error;
            const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"), &error);
            QVERIFY2(gt.has_value(), qPrintable(error));
            const CandidateList c = ChangePointDetector::detectCuts(cmuTakes().at(QLatin1String(t)), settings);
            tight += matchCuts(*gt, framesOf(c), 0.25).counts;
            headline += matchCuts(*gt, framesOf(c), 0.5).counts;
            log << QStringLiteral("%1: %2").arg(QLatin1String(t), framesText(c));
        }
        const QString msg = QStringLiteral("+-0.25 s %1/%2, +-0.5 s %3/%4; %5")
                                .arg(tight.matched).arg(tight.detected).arg(headline.matched).arg(headline.detected)
                                .arg(log.join(QStringLiteral("; ")));
        qInfo("multi-scale %s", qPrintable(msg));
        QVERIFY2(tight.matched >= 9 && headline.matched >= 12 && headline.detected <= 14, qPrintable(msg));
    }

    /**
     * Why the speed and not the signed velocity (ChangePointSettings::signedVelocity): in
     * 13_29 the twist (frames 469-1212, arms at ~25 deg/s) and the arm circles (1213-1920,
     * ~90 deg/s) go through similar poses. With the signed velocity, which swings around 0 in
     * both, the detector sees one action from the first cut to the toe touches; with the
     * speed it cuts between them.
     */
    void speedSeparatesTwistFromArmCircles()
    {
        const FeatureSignal &s = cmuTakes().at(QStringLiteral("13_29"));
        const auto cutsBetween = [](const CandidateList &c, int from, int to) {
            return std::count_if(c.begin(), c.end(), [&](const Candidate &x) { return x.frame > from && x.frame < to; });
        };
        ChangePointSettings speed;
        const CandidateList withSpeed = ChangePointDetector::detectCuts(s, speed);
        QVERIFY2(cutsBetween(withSpeed, 1000, 1700) == 1, qPrintable(framesText(withSpeed)));
        ChangePointSettings velocity;
        velocity.signedVelocity = true;
        const CandidateList withVelocity = ChangePointDetector::detectCuts(s, velocity);
        QVERIFY2(cutsBetween(withVelocity, 1000, 1700) == 0, qPrintable(framesText(withVelocity)));
        // Both keep the cuts that do not depend on it: after the jumping jacks and before the squats.
        for (const CandidateList *c : {&withSpeed, &withVelocity}) {
            QVERIFY2(cutsBetween(*c, 409, 529) == 1, qPrintable(framesText(*c)));
            QVERIFY2(cutsBetween(*c, 3745, 3865) == 1, qPrintable(framesText(*c)));
        }
    }

    /**
     * The same real takes at 30 fps (every 4th frame after the T-pose, as a 30 fps export
     * would hold) give the same change points: every cut within 0.2 s of the 120 fps cut,
     * and the same pooled score at +-0.5 s. Settings are in seconds, so the frame rate
     * must not matter.
     */
    void realTakesAt30FpsCutAlike()
    {
        const ChangePointDetector cp;
        MatchCounts at120, at30;
        for (const char *t : {"13_29", "13_30", "14_14"}) {
            const FeatureSignal &full = cmuTakes().at(QLatin1String(t));
            FeatureSignal low;
            low.frameTime = full.frameTime * 4;
            low.boneMap = full.boneMap;
            std::vector<int> rows{0};
            for (int f = 1; f < full.frameCount; f += 4)
                rows.push_back(f);
            for (int f : rows) {
                for (int k = 0; k < kLimbBoneCount; ++k)
                    low.angles.push_back(full.angle(f, k));
                low.q.push_back(full.q[static_cast<size_t>(f)]);
            }
            low.frameCount = static_cast<int>(rows.size());
            const CandidateList hi = cp.detect(full, DetectionParams()).candidates;
            std::vector<int> mapped;
            for (const Candidate &c : cp.detect(low, DetectionParams()).candidates)
                mapped.push_back(rows[static_cast<size_t>(c.frame)]);
            const QString msg = QStringLiteral("%1: 120 fps %2; 30 fps, as 120 fps frames:").arg(QLatin1String(t), framesText(hi))
                + [&] { QString x; for (int f : mapped) x += QLatin1Char(' ') + QString::number(f); return x; }();
            QVERIFY2(mapped.size() == hi.size(), qPrintable(msg));
            for (size_t i = 0; i < hi.size(); ++i)
                QVERIFY2(std::abs(mapped[i] - hi[i].frame) * full.frameTime <= 0.2 + 1e-9, qPrintable(msg));
            const auto gt = GroundTruth::readFile(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"));
            QVERIFY(gt.has_value());
            at120 += matchCuts(*gt, framesOf(hi), 0.5).counts;
            at30 += matchCuts(*gt, mapped, 0.5).counts;
        }
        QCOMPARE(at30.matched, at120.matched);
        QCOMPARE(at30.detected, at120.detected);
    }

    /** Long takes are analysed at a lower rate instead of allocating an n^2 kernel. */
    void longTakeIsBounded()
    {
        const FeatureSignal s = syntheticSignal(600.0, 120.0, [](double t, int b) { return armsThenLegs(t, b, 300.0); });
        ChangePointSettings settings;
        const CandidateList c = ChangePointDetector::detectCuts(s, settings);
        QVERIFY2(c.size() == 1, qPrintable(framesText(c)));
        QVERIFY(std::abs(c.front().frame * s.frameTime - 300.0) <= 1.0);
    }
};

QTEST_GUILESS_MAIN(TestDetectors)
#include "tst_detectors.moc"
