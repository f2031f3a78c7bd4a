// SPDX-License-Identifier: GPL-3.0-or-later
// The "Automatic" detector choice: leave-one-take-out over a project's curated takes decides
// between the change points and the library, on the annotated CMU takes.
#include "concatenatedtakes.h"
#include "curatedtakes.h"
#include "retrieval/detectorchooser.h"

#include <QTest>

using namespace mocapcut;
using mocapcut::testing::curatedFromTruth;

namespace {
const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);
}

class TestDetectorChooser : public QObject {
    Q_OBJECT

private slots:
    /** The protocol: a proposal within 0.1 s costs nothing, one further than 0.5 s a delete and an insert. */
    void editsFollowTheProtocol()
    {
        QCOMPARE(DetectorChooser::edits({100, 500}, {110, 300}, 120.0, 1000), 2);      // 500 deleted, 300 inserted
        QCOMPARE(DetectorChooser::edits({100, 340}, {110, 300}, 120.0, 1000), 1);      // 340 dragged (0.33 s)
        QCOMPARE(DetectorChooser::edits({}, {110, 300}, 120.0, 1000), 2);              // by hand
        QCOMPARE(DetectorChooser::edits({110, 300}, {110, 300}, 120.0, 1000), 0);
    }

    /**
     * The three annotated takes, each held out in turn: the edits each detector's proposals
     * needed, per take, and the choice follows the fewer (docs/EVALUATION.md gives the
     * per-take numbers of both detectors).
     */
    void choosesByLeaveOneTakeOut()
    {
        std::vector<CuratedTake> curated;
        for (const auto &[name, t] : testing::annotatedTakes(kData))
            curated.push_back(curatedFromTruth(t));
        const DetectorChoice c = DetectorChooser::choose(curated);
        qInfo("%s library %.3f changepoint %.3f (param %.2f) by hand %.3f: %s", qPrintable(c.method), c.libraryEdits, c.changepointEdits, c.param,
              c.byHand, qPrintable(c.explanation()));
        QCOMPARE(c.heldOutTakes, 3);
        QCOMPARE(c.byHand, 14.0 / 3);
        QCOMPARE(qRound(c.libraryEdits * 3), 10);      // the change points at the shipped sensitivity (0.5), 13_29's recognition cut, labels
        QCOMPARE(qRound(c.changepointEdits * 3), 11);  // the change points at the shipped sensitivity, without the recognition cut
        QCOMPARE(c.param, DetectorChooser::kChangePointSensitivity);
        QCOMPARE(c.method == QLatin1String("library"), c.libraryEdits <= c.changepointEdits);
        QCOMPARE(c.method, QStringLiteral("library"));  // a tie goes to the library, for its labels
        QVERIFY(c.explanation().contains(QStringLiteral("on 3 curated take")));
        QVERIFY(!c.cancelled);
    }

    /**
     * The command line knows curated takes from their cached samples, the editor from their
     * motion once shown: both must make the same choice, for the same reasons.
     */
    void cachedSamplesChooseAsTheMotionDoes()
    {
        std::vector<CuratedTake> fromMotion, fromCache;
        for (const auto &[name, t] : testing::annotatedTakes(kData)) {
            fromMotion.push_back(curatedFromTruth(t));
            CuratedTake cached = fromMotion.back();
            cached.samples = std::make_shared<LabelSamples>(LabelLibrary::samplesOf(*cached.features, *cached.directions, cached.boneLengths));
            cached.features.reset();
            cached.directions.reset();
            fromCache.push_back(std::move(cached));
        }
        const DetectorChoice a = DetectorChooser::choose(fromMotion);
        const DetectorChoice b = DetectorChooser::choose(fromCache);
        QCOMPARE(b.method, a.method);
        QCOMPARE(b.param, a.param);
        QCOMPARE(b.libraryEdits, a.libraryEdits);
        QCOMPARE(b.changepointEdits, a.changepointEdits);
        QCOMPARE(b.explanation(), a.explanation());
    }

    /** One curated take gives nothing to hold out: the library learns from it; none: the change points. */
    void oneTakeIsNotEvidence()
    {
        const auto &takes = testing::annotatedTakes(kData);
        const DetectorChoice one = DetectorChooser::choose({curatedFromTruth(takes.begin()->second)});
        QCOMPARE(one.method, QStringLiteral("library"));
        QCOMPARE(one.heldOutTakes, 0);
        QVERIFY(one.explanation().contains(QStringLiteral("too few")));
        const DetectorChoice none = DetectorChooser::choose({});
        QCOMPARE(none.method, QStringLiteral("changepoint"));
        QCOMPARE(none.param, 0.5);
    }

    void cancels()
    {
        std::vector<CuratedTake> curated;
        for (const auto &[name, t] : testing::annotatedTakes(kData))
            curated.push_back(curatedFromTruth(t));
        const std::atomic<bool> cancel{true};
        QVERIFY(DetectorChooser::choose(curated, &cancel).cancelled);
    }
};

QTEST_GUILESS_MAIN(TestDetectorChooser)
#include "tst_detectorchooser.moc"
