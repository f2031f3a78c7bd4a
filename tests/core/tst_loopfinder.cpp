// SPDX-License-Identifier: GPL-3.0-or-later
// The loop finder (core/analysis/loopfinder, posedistance) and the seam blend (core/io/seamblend)
// on the annotated CMU takes: cyclic segments give a loop of whole cycles inside the clip
// whose seam is far smoother than the segment's own (and, eased by the export's seam
// blend, within 1.5x the clip's median frame-to-frame pose change); a clip of two
// different actions is refused; bad ranges and takes without features say why.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/loopfinder.h"
#include "analysis/posedistance.h"
#include "io/seamblend.h"
#include "io/takereader.h"

#include <QtTest>

#include <map>

using namespace mocapcut;

namespace {

struct Loaded {
    Take take;
    FeatureSignal features;
};

/** A CMU take of tests/data with its features, loaded once per test run. */
const Loaded &cmu(const char *name)
{
    static std::map<QString, Loaded> cache;
    const QString key = QString::fromLatin1(name);
    auto it = cache.find(key);
    if (it == cache.end()) {
        Loaded l;
        LoadError error;
        const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + key + QStringLiteral(".bvh");
        if (!readTake(path, l.take, error))
            qFatal("cannot read %s: %s", qPrintable(path), qPrintable(error.toString()));
        QString why;
        if (!computeFeatures(l.take, detectBoneMap(l.take.skeleton).map, l.features, &why))
            qFatal("no features for %s: %s", qPrintable(path), qPrintable(why));
        it = cache.emplace(key, std::move(l)).first;
    }
    return it->second;
}

/** The seam jump (last -> first pose distance) of a blended loop, and its clouds' largest blended step. */
double blendedSeam(const Take &source, const LoopProposal &loop, int frames)
{
    Take t;
    t.skeleton = source.skeleton;
    t.upAxis = source.upAxis;
    t.motion = loopWithSeamBlend(source, loop.first, loop.last, frames);
    PoseClouds clouds;
    clouds.build(t.skeleton, t.motion, t.upAxis, 0, t.motion.frameCount() - 1);
    return clouds.distance(clouds.frameCount() - 1, 0);
}

} // namespace

class TestLoopFinder : public QObject {
    Q_OBJECT
private slots:
    void cyclicSegments_data()
    {
        QTest::addColumn<QString>("take");
        QTest::addColumn<int>("first");
        QTest::addColumn<int>("last");
        // Annotated segments of tests/data/groundtruth (mocap6).
        QTest::newRow("13_29 JumpJack") << "13_29" << 1 << 468;
        QTest::newRow("13_30 KneeRaise") << "13_30" << 805 << 1416;
        QTest::newRow("14_14 ArmCircle") << "14_14" << 2281 << 3576;
        QTest::newRow("14_14 Squat") << "14_14" << 1045 << 1608;
    }

    void cyclicSegments()
    {
        QFETCH(QString, take);
        QFETCH(int, first);
        QFETCH(int, last);
        const Loaded &l = cmu(qPrintable(take));
        const LoopProposal loop = findLoop(l.take, l.features, first, last);
        QVERIFY2(loop.found, qPrintable(loop.reason));
        QVERIFY(loop.first >= first && loop.last <= last);
        QVERIFY(loop.cycles >= 1);
        // A whole number of cycles: within a third of a period of cycles x period.
        QVERIFY2(std::abs(loop.frameCount() - loop.cycles * loop.periodFrames) <= loop.periodFrames / 3.0 + 1,
                 qPrintable(QStringLiteral("%1 frames for %2 cycles of %3").arg(loop.frameCount()).arg(loop.cycles).arg(loop.periodFrames)));
        QVERIFY(loop.medianStep > 0);
        // The proposed seam is several times smoother than the segment's own seam...
        QVERIFY2(loop.seamJump * 3 < loop.naiveSeamJump,
                 qPrintable(QStringLiteral("seam %1 vs naive %2").arg(loop.seamJump).arg(loop.naiveSeamJump)));
        // ... and, with the export's seam blend over 0.1 s, within 1.5x the median step.
        const double eased = blendedSeam(l.take, loop, 12);
        QVERIFY2(eased <= 1.5 * loop.medianStep,
                 qPrintable(QStringLiteral("blended seam %1, median step %2").arg(eased).arg(loop.medianStep)));
        // Without the blend the jump is the raw seam.
        QVERIFY(std::abs(blendedSeam(l.take, loop, 0) - loop.seamJump) < 1e-6);
    }

    void fixedCycleCount()
    {
        const Loaded &l = cmu("13_29");
        const LoopProposal one = findLoop(l.take, l.features, 1, 468);
        QVERIFY(one.found);
        LoopOptions options;
        options.cycles = 3;
        const LoopProposal three = findLoop(l.take, l.features, 1, 468, options);
        QVERIFY2(three.found, qPrintable(three.reason));
        QCOMPARE(three.cycles, 3);
        QVERIFY(std::abs(three.frameCount() - 3 * three.periodFrames) <= three.periodFrames / 3.0 + 1);
        options.cycles = 40;  // far more than 3.9 s of jumping jacks hold
        const LoopProposal tooMany = findLoop(l.take, l.features, 1, 468, options);
        QVERIFY(!tooMany.found);
        QVERIFY(tooMany.reason.contains(QStringLiteral("too short")));
    }

    void automaticCycleCount_data()
    {
        QTest::addColumn<QString>("take");
        QTest::addColumn<int>("first");
        QTest::addColumn<int>("last");
        QTest::addColumn<int>("cycles");
        // 13_29's jumping jacks repeat so evenly that two cycles cost 0.7 frame steps more
        // than the smoothest single one; its squats drift (two cycles: +14 steps).
        QTest::newRow("13_29 JumpJack") << "13_29" << 1 << 468 << 2;
        QTest::newRow("13_29 Squat") << "13_29" << 3805 << 4592 << 1;
    }

    void automaticCycleCount()
    {
        QFETCH(QString, take);
        QFETCH(int, first);
        QFETCH(int, last);
        QFETCH(int, cycles);
        const Loaded &l = cmu(qPrintable(take));
        const LoopProposal loop = findLoop(l.take, l.features, first, last);
        QVERIFY2(loop.found, qPrintable(loop.reason));
        QCOMPARE(loop.cycles, cycles);
        QVERIFY(loop.medianMetricStep > 0);
        // The rule: the longest loop within one median step (of the seam metric) of the smoothest.
        double smoothest = loop.seamMetric;
        for (const LoopCandidate &c : loop.candidates)
            smoothest = std::min(smoothest, c.seamMetric);
        QVERIFY(loop.seamMetric <= smoothest + LoopOptions().preferLongerWithinSteps * loop.medianMetricStep + 1e-9);
        for (const LoopCandidate &c : loop.candidates)
            if (c.frameCount() > loop.frameCount())
                QVERIFY2(c.seamMetric > smoothest + loop.medianMetricStep,
                         qPrintable(QStringLiteral("%1 cycles, metric %2, smoothest %3, step %4")
                                        .arg(c.cycles).arg(c.seamMetric).arg(smoothest).arg(loop.medianMetricStep)));
        // Each candidate period is searched once: no two candidates are the same loop.
        for (size_t i = 1; i < loop.candidates.size(); ++i)
            QVERIFY(loop.candidates[i].first != loop.candidates[i - 1].first || loop.candidates[i].last != loop.candidates[i - 1].last);
    }

    void refusesTwoActions()
    {
        // The second half of the one-hand toe touches and the first half of the knee raises.
        const Loaded &l = cmu("13_29");
        const LoopProposal loop = findLoop(l.take, l.features, 2310, 3252);
        QVERIFY(!loop.found);
        QVERIFY(loop.reason.contains(QStringLiteral("No repeating cycle found")));
        QVERIFY(loop.naiveSeamJump > 0);  // the clip's numbers are still reported
    }

    void badInput()
    {
        const Loaded &l = cmu("13_29");
        LoopProposal loop = findLoop(l.take, l.features, 400, 300);
        QVERIFY(!loop.found);
        QVERIFY(!loop.reason.isEmpty());
        loop = findLoop(l.take, l.features, 0, l.take.motion.frameCount());
        QVERIFY(!loop.found);
        QVERIFY(!loop.reason.isEmpty());
        loop = findLoop(l.take, FeatureSignal(), 1, 468);
        QVERIFY(!loop.found);
        QVERIFY(loop.reason.contains(QStringLiteral("features")));
        // A clip far too short for two cycles.
        loop = findLoop(l.take, l.features, 100, 110);
        QVERIFY(!loop.found);
    }

    void poseDistanceIgnoresHeadingAndPlace()
    {
        // The same poses, turned about the vertical and moved: the metric does not see it.
        const Loaded &l = cmu("13_29");
        Take turned = l.take;
        const Joint &root = turned.skeleton.joint(0);
        int ry = -1, px = -1, pz = -1;
        for (size_t c = 0; c < root.channels.size(); ++c) {
            const int column = root.firstChannel + static_cast<int>(c);
            if (root.channels[c] == Channel::Yrotation)
                ry = column;
            if (root.channels[c] == Channel::Xposition)
                px = column;
            if (root.channels[c] == Channel::Zposition)
                pz = column;
        }
        QVERIFY(ry >= 0 && px >= 0 && pz >= 0);
        // cgspeed roots are "Zrotation Yrotation Xrotation": a turn about Y is exact only for
        // a zero Z rotation, so set it to zero in both copies.
        Take upright = l.take;
        const int rz = root.firstChannel + 3;
        QCOMPARE(root.channels[3], Channel::Zrotation);
        for (int f = 100; f <= 110; ++f) {
            upright.motion.row(f)[rz] = 0;
            turned.motion.row(f)[rz] = 0;
            turned.motion.row(f)[ry] += 70.0f;
            turned.motion.row(f)[px] += 25.0f;
            turned.motion.row(f)[pz] -= 40.0f;
        }
        PoseClouds a, b;
        a.build(upright.skeleton, upright.motion, upright.upAxis, 100, 110);
        b.build(turned.skeleton, turned.motion, turned.upAxis, 100, 110);
        QCOMPARE(a.frameCount(), 11);
        QCOMPARE(a.distance(5, 5, 3, 1), 0.0);
        QVERIFY(a.distance(0, 10, 2, 2) > 0.1);
        QCOMPARE(a.distance(0, 10), a.distance(10, 0));
        // Frame i of a against frame i of b: one cloud each, through the pair sums.
        for (int i = 0; i <= 10; i += 5) {
            AlignmentSums s;
            const float *p = a.coordinates(i), *q = b.coordinates(i);
            const int n = a.pointCount();
            s.points = n;
            for (int k = 0; k < n; ++k) {
                const double pa = p[k], pb = p[n + k], pv = p[2 * n + k];
                const double qa = q[k], qb = q[n + k], qv = q[2 * n + k];
                s.dot += pa * qa + pb * qb;
                s.cross += pb * qa - pa * qb;
                s.vertical += pv * qv;
                s.pa += pa;
                s.pb += pb;
                s.qa += qa;
                s.qb += qb;
                s.pNorm += pa * pa + pb * pb + pv * pv;
                s.qNorm += qa * qa + qb * qb + qv * qv;
            }
            QVERIFY2(std::sqrt(s.alignedMeanSquare()) < 1e-3, qPrintable(QString::number(std::sqrt(s.alignedMeanSquare()))));
        }
    }

    void seamBlendEndsOnTheLeadIn()
    {
        const Loaded &l = cmu("13_29");
        const int first = 272, last = 404, frames = 12;
        const Motion blended = loopWithSeamBlend(l.take, first, last, frames);
        QCOMPARE(blended.frameCount(), last - first + 1);
        QCOMPARE(blended.frameTime(), l.take.motion.frameTime());
        // Frames before the blend are untouched.
        for (int f = 0; f < blended.frameCount() - frames; ++f)
            QVERIFY(std::equal(blended.row(f), blended.row(f) + blended.channelCount(), l.take.motion.row(first + f)));
        // The last frame is the pose just before the first one, one loop further on.
        Take t;
        t.skeleton = l.take.skeleton;
        t.upAxis = l.take.upAxis;
        t.motion = blended;
        PoseClouds b, o;
        b.build(t.skeleton, t.motion, t.upAxis, 0, blended.frameCount() - 1);
        o.build(l.take.skeleton, l.take.motion, l.take.upAxis, first - 1, first - 1);
        const float *p = b.coordinates(b.frameCount() - 1), *q = o.coordinates(0);
        const int n = b.pointCount();
        double worst = 0;
        for (int k = 0; k < 2 * n; ++k)  // ground plane, root-relative
            worst = std::max(worst, double(std::abs(p[k] - q[k])));
        // Heights are relative to each cloud's first root height: equal up to one constant.
        const double offset = double(p[2 * n]) - q[2 * n];
        for (int k = 2 * n; k < 3 * n; ++k)
            worst = std::max(worst, std::abs(double(p[k]) - q[k] - offset));
        QVERIFY2(worst < 1e-2, qPrintable(QString::number(worst)));
        // The root keeps travelling: its ground-plane position is carried by one loop.
        const float *row = blended.row(blended.frameCount() - 1);
        const Motion &m = l.take.motion;
        const int px = l.take.skeleton.joint(0).firstChannel;  // Xposition
        QCOMPARE(row[px], m.value(first - 1, px) + (m.value(first + (last - first + 1), px) - m.value(first, px)));
        // Zero frames: the slice as it is.
        QCOMPARE(loopWithSeamBlend(l.take, first, last, 0), m.slice(first, last));
    }
};

QTEST_GUILESS_MAIN(TestLoopFinder)
#include "tst_loopfinder.moc"
