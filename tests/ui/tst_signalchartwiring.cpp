// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's wiring of the chart's range selection: a Shift+drag on the
// chart becomes the similarity query, "Find similar motions" from the chart
// searches it, and opening a match selects its range on the chart.
#include "chart/signalchart.h"
#include "similarity/similaritypanel.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

#include <QLabel>
#include <QSignalSpy>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestSignalChartWiring : public QObject {
    Q_OBJECT
private slots:
    void rangeBecomesTheSimilarityQuery()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        // Two takes, so the search has somewhere else to look.
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        w.resize(1500, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCoreApplication::processEvents();
        SignalChart *chart = w.chart();
        auto *query = w.findChild<QLabel *>(QStringLiteral("similarityQuery"));
        auto *panel = w.findChild<SimilarityPanel *>();
        QVERIFY(query && panel);
        MotionDocument *doc = chart->document();
        QVERIFY(doc);

        // Shift+drag from the middle of the longest clip (away from cut lines and the playhead).
        int clip = 0;
        for (int i = 1; i < doc->clipCount(); ++i)
            if (doc->clip(i).frameCount() > doc->clip(clip).frameCount())
                clip = i;
        const int from = (doc->clip(clip).first + doc->clip(clip).last) / 2;
        const int to = std::min(doc->frameCount() - 1, from + 600);
        auto posOf = [&](double frame) {
            const QRectF plot = chart->plotRect();
            return QPointF(chart->mapFromScene(QPointF(chart->xOfFrame(frame), plot.top() + plot.height() * 0.6)));
        };
        QWidget *vp = chart->viewport();
        sendMouse(vp, QEvent::MouseButtonPress, posOf(from), Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
        for (int s = 1; s <= 6; ++s)
            sendMouse(vp, QEvent::MouseMove, posOf(from + (to - from) * s / 6.0), Qt::NoButton, Qt::LeftButton,
                      Qt::ShiftModifier);
        sendMouse(vp, QEvent::MouseButtonRelease, posOf(to), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
        QVERIFY(chart->hasSelectedRange());
        const auto [first, last] = chart->selectedRange();
        QVERIFY2(query->text().contains(QString::number(first)) && query->text().contains(QString::number(last)),
                 qPrintable(query->text()));

        // "Find similar motions" from the chart runs the search for that range.
        QSignalSpy busy(panel, &SimilarityPanel::busyChanged);
        QMetaObject::invokeMethod(chart, "findSimilarRequested", Q_ARG(int, first), Q_ARG(int, last));
        // (The panel starts a search only for a valid query; what it finds is tst_similarity's business.)
        QTRY_VERIFY_WITH_TIMEOUT(busy.count() >= 1, 5000);
        QCOMPARE(busy.first().at(0).toBool(), true);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isSearching(), 20000);

        // Clicking a clip makes the clip the query again.
        QTest::mouseClick(vp, Qt::LeftButton, Qt::NoModifier, posOf(from - 40).toPoint());
        QVERIFY(!chart->hasSelectedRange());
        const Clip c = doc->clip(chart->selectedClip());
        QVERIFY2(query->text().contains(QString::number(c.first)) && query->text().contains(QString::number(c.last)),
                 qPrintable(query->text()));
    }
};

QTEST_MAIN(TestSignalChartWiring)
#include "tst_signalchartwiring.moc"
