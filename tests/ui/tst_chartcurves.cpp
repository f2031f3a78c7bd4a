// SPDX-License-Identifier: GPL-3.0-or-later
// ChartCurves: the signal chart's own curve painting (Qt Charts only keeps the legend), and
// the editor's chart drawing a lazy take's curves from the feature cache before its motion.
#include "cachedprojecthelpers.h"

#include "chart/chartcurves.h"
#include "document/project.h"
#include "project/takeloader.h"
#include "featurepalette.h"
#include "chart/signalchart.h"
#include "signalcharttestutil.h"

#include <QImage>
#include <QPainter>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>
#include <utility>

using namespace mocapcut;

namespace {

const QColor kRed(255, 0, 0);

bool isRed(const QImage &img, int x, int y)
{
    const QColor c = img.pixelColor(x, y);
    return c.alpha() > 128 && c.red() > 128 && c.green() < 100;
}

bool isEmpty(const QImage &img, int x, int y)
{
    return img.pixelColor(x, y).alpha() == 0;
}

/** One visible red curve through these points. */
ChartCurves redCurve(const QList<QPointF> &points)
{
    ChartCurves curves;
    curves.resize(1);
    ChartCurves::Curve &c = curves.curve(0);
    c.pen = QPen(kRed, 3);
    c.visible = true;
    c.points = points;
    return curves;
}

/** Pixel columns of the chart's plot that show colour somewhere, and the plot's width. */
std::pair<int, int> columnsWith(SignalChart &chart, const QColor &colour)
{
    const QImage img = chart.grab().toImage();
    const QRect plot = chart.plotRect().toAlignedRect().adjusted(2, SignalChart::kLabelStripHeight + 2, -2, -2);
    int columns = 0;
    for (int x = plot.left(); x <= plot.right(); ++x)
        for (int y = plot.top(); y <= plot.bottom(); ++y) {
            const QColor c = img.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) < 24 && std::abs(c.green() - colour.green()) < 24
                && std::abs(c.blue() - colour.blue()) < 24) {
                ++columns;
                break;
            }
        }
    return {columns, plot.width()};
}

const QColor kFilteredCurve(0x4f, 0xb0, 0xff);

QImage paint(const ChartCurves &curves, const QRectF &plot, double x0, double x1, double y0, double y1)
{
    QImage img(200, 200, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    curves.paint(&p, plot, x0, x1, y0, y1);
    return img;
}

} // namespace

class TestChartCurves : public QObject, uitest::SignalChartFixture {
    Q_OBJECT
private slots:
    /** Data maps onto the plot rectangle with y up, as Qt Charts maps its series. */
    void mapsDataOntoThePlot()
    {
        const ChartCurves curves = redCurve({QPointF(0, 0), QPointF(10, 10)}); // the diagonal, bottom-left to top-right
        const QImage img = paint(curves, QRectF(50, 50, 100, 100), 0, 10, 0, 10);
        QVERIFY(isRed(img, 100, 100)); // middle
        QVERIFY(isRed(img, 60, 140));  // near (1, 1): low left
        QVERIFY(isRed(img, 140, 60));  // near (9, 9): high right
        QVERIFY(isEmpty(img, 60, 60)); // high left: not on the line
        QVERIFY(isEmpty(img, 140, 140));
    }

    /** Nothing is drawn outside the plot, even for points outside the visible range. */
    void clipsToThePlot()
    {
        const ChartCurves curves = redCurve({QPointF(-10, 5), QPointF(20, 5)}); // a horizontal line wider than the range
        const QImage img = paint(curves, QRectF(50, 50, 100, 100), 0, 10, 0, 10);
        QVERIFY(isRed(img, 55, 100));
        QVERIFY(isRed(img, 145, 100));
        QVERIFY(isEmpty(img, 40, 100));
        QVERIFY(isEmpty(img, 160, 100));
    }

    /** Hidden curves and curves of one point draw nothing; an empty range draws nothing. */
    void drawsOnlyVisibleCurves()
    {
        ChartCurves curves;
        curves.resize(2);
        curves.curve(0).pen = QPen(kRed, 3);
        curves.curve(0).points = {QPointF(0, 5), QPointF(10, 5)};
        curves.curve(0).visible = false;
        curves.curve(1).pen = QPen(kRed, 3);
        curves.curve(1).points = {QPointF(5, 5)};
        curves.curve(1).visible = true;
        QImage img = paint(curves, QRectF(50, 50, 100, 100), 0, 10, 0, 10);
        QVERIFY(isEmpty(img, 100, 100));
        curves.curve(0).visible = true;
        img = paint(curves, QRectF(50, 50, 100, 100), 0, 0, 0, 10); // xMax == xMin
        QVERIFY(isEmpty(img, 100, 100));
        img = paint(curves, QRectF(50, 50, 100, 100), 0, 10, 0, 10);
        QVERIFY(isRed(img, 100, 100));
    }

    /**
     * In the editor's chart (the sample take) the filtered curve, drawn by ChartCurves since the
     * Qt Charts series hold no points, covers every pixel column of the plot; the bone-angle
     * curves add their colours when shown and are gone again when hidden.
     */
    void chartDrawsItsCurves()
    {
        QVERIFY(setUp());
        const auto columnsWith = [&](const QColor &colour) { return ::columnsWith(*mChart, colour); };
        const auto [filtered, width] = columnsWith(kFilteredCurve);
        QVERIFY2(filtered >= width * 95 / 100, qPrintable(QStringLiteral("%1 of %2 columns").arg(filtered).arg(width)));
        const QColor bone = featureBoneColor(FeatureBone::LeftThigh);
        const int before = columnsWith(bone).first;
        mChart->setShowBoneAngles(true);
        const int shown = columnsWith(bone).first;
        QVERIFY2(shown >= width / 2 && shown > before + width / 3, qPrintable(QStringLiteral("%1 -> %2 of %3").arg(before).arg(shown).arg(width)));
        mChart->setShowBoneAngles(false);
        QVERIFY(columnsWith(bone).first <= before + width / 20);
        tearDown();
    }

    /**
     * A take opened from the feature cache is shown with its curves while its motion is still
     * being read (TakeLoader puts the cached features in first); the motion changes nothing
     * of what is drawn.
     */
    void lazyTakeIsDrawnFromTheCacheWhileItsMotionLoads()
    {
        QStandardPaths::setTestModeEnabled(true);
        QTemporaryDir dir;
        QStringList sources;
        testing::TakeProjectSetup setup;
        setup.buildCache = true;
        const QString path = testing::makeTakeProject(dir, {"13_29", "14_20"}, sources, setup);
        Project project;
        TakeLoader loader(&project);
        CachedProject cache;
        LoadError e;
        QVERIFY(openCachedProject(path, {}, cache, e));
        applyLoadedProject(project, cache.loaded);
        loader.adoptCache(std::move(cache));
        SignalChart chart;
        chart.resize(1400, 320);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        MotionDocument *doc = project.take(0);
        chart.setDocument(doc);
        const auto [before, width] = columnsWith(chart, kFilteredCurve);
        QVERIFY2(before < width / 20, qPrintable(QStringLiteral("%1 of %2 columns before the take is shown").arg(before).arg(width)));
        loader.show(doc);
        {
            const TakeLoader::Hold hold(&loader); // a finished read now waits: what is drawn comes from the cache
            QCoreApplication::processEvents();
            QVERIFY(loader.isLoading(doc));
            QVERIFY(!doc->isMotionLoaded());
            const int whileLoading = columnsWith(chart, kFilteredCurve).first;
            QVERIFY2(whileLoading >= width * 95 / 100, qPrintable(QStringLiteral("%1 of %2 columns while loading").arg(whileLoading).arg(width)));
        }
        loader.waitForIdle();
        QVERIFY(doc->isMotionLoaded());
        const int loaded = columnsWith(chart, kFilteredCurve).first;
        QVERIFY2(loaded >= width * 95 / 100, qPrintable(QStringLiteral("%1 of %2 columns loaded").arg(loaded).arg(width)));
    }
};

QTEST_MAIN(TestChartCurves)
#include "tst_chartcurves.moc"
