// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QPen>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <vector>

QT_BEGIN_NAMESPACE
class QPainter;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * The signal chart's curves, drawn with QPainter::drawPolyline instead of by Qt Charts.
 *
 * Qt Charts rebuilds every line series' stroked hover shape (QPainterPathStroker, with
 * its joins) on each update: for ~3,000 points per curve that was almost all of every zoom
 * or pan step (docs/PERFORMANCE.md, section 5). The QLineSeries stay, empty, for the
 * legend; the points (frame, value) live here and are painted into SceneLayer's cache with
 * the same pens, clipped to the plot area, in the order of the series (later curves on top).
 */
class ChartCurves {
public:
    struct Curve {
        QPen pen;
        bool visible = false;
        QList<QPointF> points; ///< (frame, value), from SeriesReducer
    };

    void resize(int count) { mCurves.resize(count); }
    int count() const { return static_cast<int>(mCurves.size()); }
    Curve &curve(int i) { return mCurves[i]; }
    const Curve &curve(int i) const { return mCurves.at(i); }

    /**
     * Draws the visible curves, mapping x in [xMin, xMax] and y in [yMin, yMax] onto plot
     * (y up), clipped to plot. Reuses one buffer: no allocation once it has grown.
     */
    void paint(QPainter *painter, const QRectF &plot, double xMin, double xMax, double yMin, double yMax) const;

private:
    QList<Curve> mCurves;
    mutable QPolygonF mMapped;
};

} // namespace mocapcut
