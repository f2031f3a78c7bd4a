// SPDX-License-Identifier: GPL-3.0-or-later
#include "chartcurves.h"

#include <QPainter>

namespace mocapcut {

void ChartCurves::paint(QPainter *painter, const QRectF &plot, double xMin, double xMax, double yMin, double yMax) const
{
    if (plot.isEmpty() || !(xMax > xMin) || !(yMax > yMin))
        return;
    const double sx = plot.width() / (xMax - xMin), sy = plot.height() / (yMax - yMin);
    painter->save();
    painter->setClipRect(plot, Qt::IntersectClip);
    painter->setBrush(Qt::NoBrush);
    for (const Curve &c : mCurves) {
        if (!c.visible || c.points.size() < 2)
            continue;
        // Separate segments (point pairs), as Qt Charts draws solid lines: a min/max-reduced
        // curve reverses direction at every pixel column, and stroking it as one polyline
        // (joins, then filling the self-overlapping outline) is far too slow for a zoom step
        // (docs/PERFORMANCE.md, section 5).
        const qsizetype n = c.points.size();
        mMapped.resize(2 * (n - 1));
        QPointF *out = mMapped.data();
        QPointF previous(plot.left() + (c.points[0].x() - xMin) * sx, plot.bottom() - (c.points[0].y() - yMin) * sy);
        for (qsizetype i = 1; i < n; ++i) {
            const QPointF &p = c.points[i];
            const QPointF next(plot.left() + (p.x() - xMin) * sx, plot.bottom() - (p.y() - yMin) * sy);
            *out++ = previous;
            *out++ = next;
            previous = next;
        }
        painter->setPen(c.pen);
        painter->drawLines(mMapped.constData(), static_cast<int>(n - 1));
    }
    painter->restore();
}

} // namespace mocapcut
