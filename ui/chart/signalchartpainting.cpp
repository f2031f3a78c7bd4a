// Painting of the signal chart's bands, cut lines and playhead, kept apart from
// the interaction code. Everything here is O(visible cuts) per repaint.
#include "clippalette.h"
#include "document/motiondocument.h"
#include "signalchart.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
const QColor kPanel(0x23, 0x25, 0x29);
const QColor kPlot(0x1b, 0x1d, 0x21);
const QColor kCandidate(0xf2, 0xb1, 0x3a);
const QColor kConfirmed(0xee, 0xf0, 0xf3);
const QColor kPlayhead(0xff, 0x4f, 0x4f);
const QColor kSelection(0x4f, 0xb0, 0xff);
} // namespace

void SignalChart::drawBackground(QPainter *painter, const QRectF &rect)
{
    painter->fillRect(rect, kPanel);
    const QRectF plot = plotRect();
    painter->fillRect(plot, kPlot);
    if (!mDocument || mDocument->frameCount() == 0)
        return;
    const int count = mDocument->clipCount();
    const int firstClip = std::max(0, mDocument->clipAt(std::max(0, int(mRange.first()))));
    const CutList &cuts = mDocument->cutList();
    painter->save();
    painter->setClipRect(plot);
    for (int i = firstClip; i < count; ++i) {
        const int first = i == 0 ? 0 : cuts.cut(i - 1).frame;
        if (first > mRange.last())
            break;
        const int last = i == count - 1 ? mDocument->frameCount() - 1 : cuts.cut(i).frame - 1;
        const double x0 = xOfFrame(first);
        const double x1 = xOfFrame(last + 1);
        if (x1 - x0 < 0.5)
            continue;
        const ClipAttributes &attr = cuts.clipAttributes(i);
        QColor c = clipColor(attr.label, i);
        c.setAlpha(attr.excluded ? 70 : 150);
        const QRectF band(x0, plot.top(), x1 - x0, plot.height());
        painter->fillRect(band, c);
        if (attr.excluded) {
            painter->fillRect(band, QBrush(QColor(0, 0, 0, 90), Qt::BDiagPattern));
        }
        if (i == mSelectedClip) {
            QColor s = kSelection;
            s.setAlpha(40);
            painter->fillRect(band, s);
        }
    }
    painter->restore();
}

void SignalChart::drawForeground(QPainter *painter, const QRectF &rect)
{
    Q_UNUSED(rect);
    const QRectF plot = plotRect();
    if (!mDocument || mDocument->frameCount() == 0 || plot.width() < 2) {
        if (!mDocument || mDocument->frameCount() == 0) {
            painter->setPen(QColor(0x8a, 0x90, 0x99));
            painter->drawText(plot, Qt::AlignCenter,
                              tr("Open a take (File \u25b8 Open Take\u2026) or drop a BVH file here"));
        }
        return;
    }
    painter->save();
    painter->setClipRect(plot.adjusted(-1, -1, 1, 1));
    const CutList &cuts = mDocument->cutList();
    const int count = mDocument->clipCount();

    // Label strip: clip labels (or numbers) on a darkened strip so curves do not clutter them.
    const QRectF strip(plot.left(), plot.top(), plot.width(), kLabelStripHeight);
    painter->fillRect(strip, QColor(0x12, 0x13, 0x16, 200));
    QFont labelFont = font();
    labelFont.setPointSizeF(labelFont.pointSizeF() * 0.9);
    painter->setFont(labelFont);
    const QFontMetricsF fm(labelFont);
    const int firstClip = std::max(0, mDocument->clipAt(std::max(0, int(mRange.first()))));
    for (int i = firstClip; i < count; ++i) {
        const int first = i == 0 ? 0 : cuts.cut(i - 1).frame;
        if (first > mRange.last())
            break;
        const int last = i == count - 1 ? mDocument->frameCount() - 1 : cuts.cut(i).frame - 1;
        const double x0 = std::max(plot.left(), xOfFrame(first));
        const double x1 = std::min(plot.right(), xOfFrame(last + 1));
        const ClipAttributes &attr = cuts.clipAttributes(i);
        QColor swatch = clipColor(attr.label, i).lighter(170);
        if (i == mSelectedClip) {
            painter->fillRect(QRectF(x0, strip.top(), x1 - x0, strip.height()), QColor(0x4f, 0xb0, 0xff, 90));
            swatch = QColor(0xff, 0xff, 0xff);
        }
        painter->fillRect(QRectF(x0, strip.bottom() - 3, x1 - x0, 3), clipColor(attr.label, i).lighter(140));
        const QString text = attr.label.isEmpty() ? QString::number(i + 1)
                                                  : tr("%1 %2").arg(i + 1).arg(attr.label);
        const double avail = x1 - x0 - 8;
        if (avail > 10) {
            painter->setPen(attr.excluded ? QColor(0x80, 0x80, 0x80) : swatch);
            const QString elided = fm.elidedText(text, Qt::ElideRight, avail);
            painter->drawText(QRectF(x0 + 4, strip.top(), avail, strip.height() - 3),
                              Qt::AlignVCenter | Qt::AlignLeft, elided);
        }
    }

    // Cut lines.
    const int selected = selectedCutFrame();
    const double tol = mRange.span() / std::max(1.0, plot.width());
    const int startCut = cuts.lowerBound(int(std::floor(mRange.first() - tol)));
    double lastX = -1e9;
    for (int i = startCut; i < cuts.cutCount(); ++i) {
        const Cut &c = cuts.cut(i);
        if (c.frame > mRange.last() + tol)
            break;
        const double x = std::round(xOfFrame(c.frame)) + 0.5;
        const bool hot = c.frame == selected || c.frame == mHoverCut;
        // With thousands of cuts on screen, one line per pixel column is enough.
        if (!hot && x - lastX < 1.0)
            continue;
        lastX = x;
        QPen pen(c.isConfirmed() ? kConfirmed : kCandidate);
        pen.setCosmetic(true);
        pen.setWidthF(hot ? 2.5 : (c.isConfirmed() ? 1.6 : 1.3));
        if (!c.isConfirmed())
            pen.setDashPattern({4.0, 3.0});
        painter->setPen(pen);
        painter->drawLine(QPointF(x, strip.bottom()), QPointF(x, plot.bottom()));
        if (hot) {
            // Handle at the top: the grab point of a selected/hovered cut.
            QPainterPath handle;
            handle.moveTo(x - 5, strip.bottom());
            handle.lineTo(x + 5, strip.bottom());
            handle.lineTo(x, strip.bottom() + 7);
            handle.closeSubpath();
            painter->fillPath(handle, pen.color());
        }
    }

    // Playhead.
    if (mPlayhead >= mRange.first() - tol && mPlayhead <= mRange.last() + tol) {
        const double x = std::round(xOfFrame(mPlayhead)) + 0.5;
        QPen pen(kPlayhead);
        pen.setWidthF(1.5);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        QPainterPath head;
        head.moveTo(x - 6, plot.top());
        head.lineTo(x + 6, plot.top());
        head.lineTo(x + 6, plot.top() + 6);
        head.lineTo(x, plot.top() + 12);
        head.lineTo(x - 6, plot.top() + 6);
        head.closeSubpath();
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->fillPath(head, kPlayhead);
    }
    painter->restore();
}

} // namespace mocapcut
