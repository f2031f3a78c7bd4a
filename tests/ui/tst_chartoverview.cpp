// SPDX-License-Identifier: GPL-3.0-or-later
// The overview strip under the zoomed chart: the whole take, the visible window as a box,
// cuts as ticks; clicking jumps, dragging the box pans.
#include "chart/chartcolors.h"
#include "chart/chartoverview.h"
#include "chart/signalchart.h"
#include "chart/signalchartpanel.h"
#include "uitestutil.h"

#include <QTest>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestChartOverview : public QObject {
    Q_OBJECT
private slots:
    void showsWhileZoomedAndNavigates()
    {
        auto doc = loadDocument();
        QVERIFY(doc->cutCount() > 5);
        SignalChartPanel panel;
        SignalChart *chart = panel.chart();
        chart->setDocument(doc.get());
        panel.resize(1400, 420);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        ChartOverview *overview = panel.overview();
        QVERIFY(overview);
        QVERIFY(!overview->isVisible());  // the whole take is on screen: nothing to navigate

        chart->setVisibleRange(1000, 1500);
        QCoreApplication::processEvents();
        QVERIFY(overview->isVisible());
        QVERIFY(overview->height() >= 16);
        QVERIFY(overview->width() > 1000);
        const QRectF box = overview->windowRect();
        QVERIFY(std::abs(box.left() - overview->xOfFrame(1000)) < 1.0);
        QVERIFY(std::abs(box.right() - overview->xOfFrame(1500)) < 1.0);
        // The strip holds the whole take: frame 0 and the last frame are at its ends.
        QVERIFY(overview->xOfFrame(0) >= 0 && overview->xOfFrame(doc->frameCount() - 1) <= overview->width());
        QVERIFY(overview->xOfFrame(doc->frameCount() - 1) - overview->xOfFrame(0) > overview->width() * 0.8);

        // Cuts are ticks (one outside the box).
        int outside = -1;
        for (int i = 0; i < doc->cutCount() && outside < 0; ++i)
            if (doc->cut(i).frame > 2000)
                outside = doc->cut(i).frame;
        QVERIFY(outside > 0);
        overview->repaint();
        const QImage image = overview->grab().toImage();
        const int tx = int(std::floor(overview->xOfFrame(outside)));
        const QColor tick = image.pixelColor(tx, overview->height() - 5);
        const QColor colour = doc->cut(doc->indexOfCut(outside)).isConfirmed() ? chartcolors::kConfirmed : chartcolors::kCandidate;
        QVERIFY2(chartcolors::contrastRatio(tick, colour) < 1.3, qPrintable(tick.name()));

        // A click outside the box centres the window there, keeping the zoom.
        const double span = chart->visibleRange().span();
        const QPoint at(int(overview->xOfFrame(3000)), overview->height() / 2);
        QTest::mouseClick(overview, Qt::LeftButton, {}, at);
        const double centre = (chart->visibleRange().first() + chart->visibleRange().last()) / 2;
        const double framesPerPixel = doc->frameCount() / double(overview->width());
        QVERIFY2(std::abs(centre - 3000) <= 2 * framesPerPixel, qPrintable(QString::number(centre)));
        QCOMPARE(chart->visibleRange().span(), span);

        // Dragging the box pans by what the mouse moved.
        const double before = chart->visibleRange().first();
        const QPoint grab = overview->windowRect().center().toPoint();
        QTest::mousePress(overview, Qt::LeftButton, {}, grab);
        QTest::mouseMove(overview, grab + QPoint(60, 0));
        QMouseEvent move(QEvent::MouseMove, QPointF(grab + QPoint(100, 0)), overview->mapToGlobal(QPointF(grab + QPoint(100, 0))),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(overview, &move);
        QTest::mouseRelease(overview, Qt::LeftButton, {}, grab + QPoint(100, 0));
        const double moved = chart->visibleRange().first() - before;
        const double expected = overview->frameAtX(grab.x() + 100) - overview->frameAtX(grab.x());
        QVERIFY2(std::abs(moved - expected) <= 2 * framesPerPixel, qPrintable(QStringLiteral("%1 vs %2").arg(moved).arg(expected)));
        QCOMPARE(chart->visibleRange().span(), span);

        chart->fitAll();
        QCoreApplication::processEvents();
        QVERIFY(!overview->isVisible());
    }
};

QTEST_MAIN(TestChartOverview)
#include "tst_chartoverview.moc"
