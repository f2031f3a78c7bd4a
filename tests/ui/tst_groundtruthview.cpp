// SPDX-License-Identifier: GPL-3.0-or-later
// Ground truth in the editor: import, marker row on the chart, live scores.
#include "analysis/evaluation.h"
#include "chart/signalchart.h"
#include "chart/truthmarkers.h"
#include "document/motiondocument.h"
#include "groundtruth/groundtruthcontroller.h"
#include "groundtruth/groundtruthpanel.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"

#include <QAction>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

QString truthPath() { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/groundtruth/13_29.json"); }

std::vector<int> cutFrames(const MotionDocument *doc)
{
    std::vector<int> frames;
    for (const Cut &c : doc->cutList().cuts())
        frames.push_back(c.frame);
    return frames;
}

} // namespace

class TestGroundTruthView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_groundtruthview"));
        QSettings().clear();
        qRegisterMetaType<MotionDocument *>();
    }

    void importShowsMarkersAndScores()
    {
        MainWindow w;
        w.resize(1400, 900);
        w.documents()->setInteractive(false);
        w.groundTruth()->setInteractive(false);
        QVERIFY(!w.actions()->importGroundTruth->isEnabled()); // no take yet
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QCOMPARE(doc->name(), QStringLiteral("13_29"));
        QVERIFY(w.actions()->importGroundTruth->isEnabled());
        QVERIFY(!w.groundTruthPanel()->hasScores());
        QVERIFY(w.truthMarkers()->cutFrames().empty());

        QSignalSpy changed(w.groundTruth(), &GroundTruthController::truthChanged);
        QVERIFY(w.groundTruth()->importFile(truthPath()));
        QCOMPARE(changed.count(), 1);
        const auto truth = GroundTruth::readFile(truthPath());
        QVERIFY(truth);
        QCOMPARE(truth->cuts.size(), size_t(5)); // 13_29: five labelled transitions

        // Markers sit at the true cut frames, inside the plot, in a strip at its bottom.
        std::vector<int> expected = truth->cuts;
        std::sort(expected.begin(), expected.end());
        QCOMPARE(w.truthMarkers()->cutFrames(), expected);
        QCOMPARE(w.truthMarkers()->windowSpans().size(), truth->windows.size());
        // The window is not shown (its 3D view needs OpenGL, offscreen has none); the
        // chart alone is laid out and grabbed.
        w.chart()->resize(1200, 320);
        w.chart()->viewport()->grab(); // delivers the pending resize events
        w.chart()->fitAll();
        QVERIFY(!w.truthMarkers()->isHidden());
        QCOMPARE(w.truthMarkers()->size(), w.chart()->viewport()->size());
        const QRectF strip = w.truthMarkers()->stripRect();
        QVERIFY(strip.width() > 100);
        for (int cut : expected) {
            const double x = w.truthMarkers()->markerX(cut);
            QVERIFY2(x >= strip.left() && x <= strip.right(), qPrintable(QString::number(cut)));
            // The chart's own mapping: frame -> scene x -> viewport x.
            QCOMPARE(x, w.chart()->mapFromScene(QPointF(w.chart()->xOfFrame(cut), 0)).x());
        }
        // Marker pixels are painted in the truth colour at the first true cut.
        const QImage image = w.chart()->viewport()->grab().toImage();
        const int x = int(std::round(w.truthMarkers()->markerX(expected.front())));
        const QColor c = image.pixelColor(x, int(strip.bottom()) - 3);
        QVERIFY2(c.green() > 150 && c.red() < 120, qPrintable(c.name()));

        // Scores equal matchCuts on the current cuts, at every tolerance.
        GroundTruthPanel *panel = w.groundTruthPanel();
        QVERIFY(panel->hasScores());
        for (size_t i = 0; i < kEvaluationTolerances.size(); ++i) {
            const MatchResult r = matchCuts(*truth, cutFrames(doc), kEvaluationTolerances[i]);
            QCOMPARE(panel->counts(i).matched, r.counts.matched);
            QCOMPARE(panel->counts(i).detected, r.counts.detected);
            QCOMPARE(panel->counts(i).truth, int(truth->cuts.size()));
            QCOMPARE(panel->counts(i).recall(), r.counts.recall());
            QCOMPARE(panel->counts(i).meanAbsOffsetSeconds(), r.counts.meanAbsOffsetSeconds());
        }
        const MatchResult headline = matchCuts(*truth, cutFrames(doc), 0.5);
        QCOMPARE(panel->editsFromCuts().total(), headline.editsFromCandidates(kDefaultDragToleranceSeconds).total());
        QCOMPARE(panel->editsFromEmpty().inserts, int(truth->cuts.size()));

        // Insert a cut at a true cut nothing matches yet: recall goes up, live.
        const double recallBefore = panel->counts(1).recall();
        QVERIFY(!headline.unmatchedTruth.empty());
        int target = -1;
        for (int t : headline.unmatchedTruth)
            if (doc->cutList().canInsert(t).isEmpty()) {
                target = t;
                break;
            }
        QVERIFY(target >= 0);
        QVERIFY(doc->insertCut(target).ok());
        QVERIFY(panel->counts(1).recall() > recallBefore);
        QCOMPARE(panel->counts(1).matched, matchCuts(*truth, cutFrames(doc), 0.5).counts.matched);
        QCOMPARE(panel->editsFromCuts().inserts, headline.editsFromCandidates(kDefaultDragToleranceSeconds).inserts - 1);
        // Undo brings the old score back; the truth itself is not an undo entry.
        const int undoCount = doc->undoStack()->count();
        doc->undoStack()->undo();
        QCOMPARE(panel->counts(1).recall(), recallBefore);
        QCOMPARE(doc->undoStack()->count(), undoCount);
        QVERIFY(w.groundTruth()->currentTruth());

        // The toggle hides the row but keeps the truth.
        w.actions()->showGroundTruth->setChecked(false);
        QVERIFY(w.truthMarkers()->isHidden());
        QCOMPARE(w.truthMarkers()->cutFrames(), expected);
        w.actions()->showGroundTruth->setChecked(true);
        QVERIFY(!w.truthMarkers()->isHidden());
    }

    void truthIsPerTake()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        w.groundTruth()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *first = w.documents()->currentDocument();
        QVERIFY(w.groundTruth()->importFile(truthPath()));
        QVERIFY(w.openPaths({QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_30.bvh")}));
        MotionDocument *second = w.documents()->currentDocument();
        QVERIFY(second && second != first);
        QVERIFY(!w.groundTruth()->currentTruth());
        QVERIFY(w.truthMarkers()->cutFrames().empty());
        QVERIFY(!w.groundTruthPanel()->hasScores());
        w.documents()->setCurrentDocument(first);
        QVERIFY(w.groundTruth()->currentTruth());
        QVERIFY(!w.truthMarkers()->cutFrames().empty());
        QVERIFY(w.groundTruthPanel()->hasScores());
    }

    void badFilesAreRefusedWithFileAndReason_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("reason");
        QTest::newRow("not json") << QByteArray("{ cuts: ") << QStringLiteral("JSON");
        QTest::newRow("no cuts") << QByteArray(R"({"fps": 120, "frames": 4593})") << QStringLiteral("cuts");
        QTest::newRow("wrong length") << QByteArray(R"({"fps": 120, "frames": 100, "cuts": [10]})") << QStringLiteral("100");
        QTest::newRow("cut outside") << QByteArray(R"({"fps": 120, "cuts": [99999]})") << QStringLiteral("99999");
    }

    void badFilesAreRefusedWithFileAndReason()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, reason);
        MainWindow w;
        w.documents()->setInteractive(false);
        w.groundTruth()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        QVERIFY(w.groundTruth()->importFile(truthPath()));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(json);
        f.close();
        QSignalSpy errors(w.groundTruth(), &GroundTruthController::errorOccurred);
        QVERIFY(!w.groundTruth()->importFile(path));
        QCOMPARE(errors.count(), 1);
        const QString message = errors.first().first().toString();
        QVERIFY2(message.contains(QStringLiteral("bad.json")), qPrintable(message));
        QVERIFY2(message.contains(reason), qPrintable(message));
        // The previous truth stays.
        QCOMPARE(w.groundTruth()->currentPath(), truthPath());
    }
};

QTEST_MAIN(TestGroundTruthView)
#include "tst_groundtruthview.moc"
