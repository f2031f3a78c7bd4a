// SPDX-License-Identifier: GPL-3.0-or-later
// The detector registry: every detector describes itself (id, names, parameter, minimum clip,
// candidate text, confidence), and the method choice of the panel, the preferences and the CLI
// is built from it. Candidates are the detectors' own on a real CMU take.
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/pcasvddetector.h"
#include "analysis/ppcadetector.h"
#include "analysis/swingdetector.h"
#include "detectortesthelpers.h"

#include <QSet>
#include <QTest>

#include <cmath>

using namespace mocapcut;

class TestDetectorRegistry : public QObject {
    Q_OBJECT
private:
    FeatureSignal mFeatures;

private slots:
    void initTestCase()
    {
        QString error;
        QVERIFY2(testing::loadFeatures(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), mFeatures, &error), qPrintable(error));
    }

    void everyDetectorDescribesItself()
    {
        QSet<QString> ids;
        for (const Detector *d : Detector::all()) {
            QVERIFY2(!ids.contains(d->id()), qPrintable(d->id()));
            ids.insert(d->id());
            QCOMPARE(Detector::find(d->id()), d);
            QVERIFY(!d->displayName().isEmpty());
            QVERIFY2(d->paramLabel().contains(QLatin1Char('&')), qPrintable(d->paramLabel())); // an accelerator for the panel
            QVERIFY(!d->paramToolTip().isEmpty());
            QVERIFY(d->minimumClipSeconds() > 0.0);
        }
        // The id constants are the ids the detectors report.
        QCOMPARE(SwingDetector().id(), QString::fromLatin1(SwingDetector::kId));
        QCOMPARE(PcaSvdDetector().id(), QString::fromLatin1(PcaSvdDetector::kId));
        QCOMPARE(PpcaDetector().id(), QString::fromLatin1(PpcaDetector::kId));
        QCOMPARE(ChangePointDetector().id(), QString::fromLatin1(ChangePointDetector::kId));
        QCOMPARE(Detector::all().front()->id(), QString::fromLatin1(SwingDetector::kId)); // the paper's rule first
        QCOMPARE(DetectionParams().method, QString::fromLatin1(SwingDetector::kId));
        QVERIFY(Detector::find(QStringLiteral("nope")) == nullptr);
        QVERIFY(Detector::find(QLatin1String(kLibraryMethodId)) == nullptr); // the library is a method, not a Detector
    }

    void swingNamesItsJumpParameter()
    {
        QCOMPARE(SwingDetector().paramLabel(), QStringLiteral("&Jump"));
        QCOMPARE(ChangePointDetector().paramLabel(), QStringLiteral("&Sensitivity"));
        QVERIFY(SwingDetector().paramToolTip() != ChangePointDetector().paramToolTip());
    }

    void methodsAreTheDetectorsThenTheLibrary()
    {
        const std::vector<DetectionMethod> methods = detectionMethods();
        QCOMPARE(methods.size(), Detector::all().size() + 1);
        for (size_t i = 0; i < Detector::all().size(); ++i) {
            const Detector *d = Detector::all()[i];
            QCOMPARE(methods[i].id, d->id());
            QCOMPARE(methods[i].displayName, d->displayName());
            QCOMPARE(methods[i].paramLabel, d->paramLabel());
            QCOMPARE(methods[i].paramToolTip, d->paramToolTip());
            QVERIFY(methods[i].usesParam);
            QVERIFY(!methods[i].learnsFromProject);
        }
        const DetectionMethod &library = methods.back();
        QCOMPARE(library.id, QString::fromLatin1(kLibraryMethodId));
        QVERIFY(library.learnsFromProject);
        QVERIFY(!library.usesParam);
        QVERIFY(!library.toolTip.isEmpty());
        QCOMPARE(detectionMethodName(library.id), library.displayName);
        QVERIFY(detectionMethod(library.id).has_value());
        QVERIFY(!detectionMethod(QStringLiteral("nope")).has_value());
        QCOMPARE(detectionMethodName(QStringLiteral("nope")), QStringLiteral("nope"));
    }

    void minimumClipComesFromTheDetector()
    {
        DetectionParams p;
        const double changePoint = ChangePointSettings().minSegmentSeconds;
        for (const char *id : {SwingDetector::kId, PcaSvdDetector::kId, PpcaDetector::kId}) {
            p.method = QLatin1String(id);
            QCOMPARE(minClipSeconds(p), 0.5);
        }
        p.method = QLatin1String(ChangePointDetector::kId);
        QCOMPARE(minClipSeconds(p), changePoint);
        p.method = QLatin1String(kLibraryMethodId); // refined change points: the same minimum
        QCOMPARE(minClipSeconds(p), changePoint);
        p.method = QStringLiteral("nope");
        QCOMPARE(minClipSeconds(p), 0.5);
        p.minGapSeconds = 2.25; // the user's minimum gap wins
        QCOMPARE(minClipSeconds(p), 2.25);
    }

    /** Each detector's candidates on 13_29 come with its own explanation and a confidence in [0, 1]. */
    void candidatesAreDescribedByTheirDetector_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("phrase");
        QTest::newRow("swing") << QString::fromLatin1(SwingDetector::kId) << QStringLiteral("swing left");
        QTest::newRow("pcasvd") << QString::fromLatin1(PcaSvdDetector::kId) << QStringLiteral("PCA-SVD at");
        QTest::newRow("ppca") << QString::fromLatin1(PpcaDetector::kId) << QStringLiteral("PPCA at");
        QTest::newRow("changepoint") << QString::fromLatin1(ChangePointDetector::kId) << QStringLiteral("MMD");
    }
    void candidatesAreDescribedByTheirDetector()
    {
        QFETCH(QString, id);
        QFETCH(QString, phrase);
        const Detector *d = Detector::find(id);
        QVERIFY(d);
        DetectionParams p;
        p.method = id;
        const CandidateList candidates = d->detect(mFeatures, p).candidates;
        QVERIFY2(!candidates.empty(), qPrintable(id));
        for (const Candidate &c : candidates) {
            QCOMPARE(c.detector, id);
            const QString text = describeCandidate(c, mFeatures.frameTime);
            QVERIFY2(text.contains(phrase), qPrintable(text));
            QCOMPARE(text, d->describeCandidate(c, mFeatures.frameTime));
            const double confidence = candidateConfidence(c);
            QVERIFY2(confidence >= 0.0 && confidence <= 1.0, qPrintable(QString::number(confidence)));
            QCOMPARE(confidence, d->confidence(c));
        }
        if (id == QLatin1String(ChangePointDetector::kId)) {
            // The cost the cut saves, in penalties: 1 - 1 / ratio.
            const Candidate &c = candidates.front();
            QVERIFY(c.ratio > 1.0f);
            QCOMPARE(candidateConfidence(c), 1.0 - 1.0 / double(c.ratio));
        }
    }

    void candidatesOfNoKnownDetector()
    {
        Candidate score;
        score.kind = Candidate::Kind::Score;
        score.frame = 120;
        score.score = 0.25f;
        score.detector = QStringLiteral("other");
        QCOMPARE(describeCandidate(score, 1.0 / 120.0), QStringLiteral("other at 1.00 s; score 0.25"));
        QCOMPARE(candidateConfidence(score), 0.25);
        score.detector.clear(); // restored by hand: no evidence
        QCOMPARE(candidateConfidence(score), 0.0);

        Candidate library = score;
        library.detector = QLatin1String(kLibraryMethodId);
        library.score = 0.8f;
        QVERIFY(describeCandidate(library, 1.0 / 120.0).contains(QStringLiteral("confidence 80 %")));
        QCOMPARE(candidateConfidence(library), double(0.8f));
        // Before a clip the library does not recognise (no label, score 0) the cut rests on its
        // change point: the confidence is the change points' own (1 - 1/ratio), and says so.
        library.score = 0.0f;
        library.ratio = 2.5f;
        QCOMPARE(candidateConfidence(library), 1.0 - 1.0 / 2.5);
        const QString why = describeCandidate(library, 1.0 / 120.0);
        QVERIFY2(why.contains(QStringLiteral("saves 2.50\u00d7")) && why.contains(QStringLiteral("no label")), qPrintable(why));
        library.ratio = 0.0f; // a split or recognition cut: no change point under it
        QCOMPARE(candidateConfidence(library), 0.0);
        const QString bare = describeCandidate(library, 1.0 / 120.0);
        QVERIFY2(bare.contains(QStringLiteral("no label")) && !bare.contains(QStringLiteral("saves")), qPrintable(bare));
    }
};

QTEST_GUILESS_MAIN(TestDetectorRegistry)
#include "tst_detectorregistry.moc"
