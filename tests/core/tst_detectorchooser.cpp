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
        QCOMPARE(qRound(c.libraryEdits * 3), 10);
        QCOMPARE(c.method == QLatin1String("library"), c.libraryEdits <= c.changepointEdits);
        QCOMPARE(c.method, QStringLiteral("library")); // 10 edits, as the change points at sensitivity 0.3: the labels decide
        QVERIFY(c.changepointEdits <= 11.0 / 3 + 1e-9); // the shipped sensitivity needs 11; the chosen one no more
        QVERIFY(c.explanation().contains(QStringLiteral("on 3 curated take")));
        QVERIFY(!c.cancelled);
    }

    /** One curated take gives nothing to hold out: the change points at the shipped sensitivity. */
    void oneTakeIsNotEvidence()
    {
        const auto &takes = testing::annotatedTakes(kData);
        const DetectorChoice c = DetectorChooser::choose({curatedFromTruth(takes.begin()->second)});
        QCOMPARE(c.method, QStringLiteral("changepoint"));
        QCOMPARE(c.param, 0.5);
        QCOMPARE(c.heldOutTakes, 0);
        QVERIFY(c.explanation().contains(QStringLiteral("no curated takes")));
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
