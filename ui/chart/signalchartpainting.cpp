// SPDX-License-Identifier: GPL-3.0-or-later
// Painting of the signal chart: bands, the cached curve layer, labels, cut
// lines, the selected range and the playhead, and the strips a change dirties.
// A repaint only looks at the clips and cuts inside the exposed rect, so the
// strip repaint of a drag step is O(cuts in the strip), not O(cuts).
#include "chartcolors.h"
#include "clippalette.h"
#include "document/motiondocument.h"
#include "loopbrackets.h"
#include "signalchart.h"

#include <QKeySequence>
#include <QPainter>
#include <QPainterPath>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
using namespace chartcolors;
/** Half-width of the widest mark drawn at a column (playhead head, cut handle, pens). */
constexpr double kStripMargin = 8.0;

/**
 * Pen of a cut line. The batched (not hot) lines are 1 px cosmetic pens: the raster
 * engine's fast cosmetic stroker only takes widths <= 1, wider or dashed-and-wide
 * pens go through the general stroker, many times the cost with a long take's cuts on
 * screen (docs/PERFORMANCE.md, "Measurements behind the code").
 */
QPen cutPen(bool confirmed, bool hot)
{
    QPen pen(confirmed ? kConfirmed : kCandidate);
    pen.setCosmetic(true);
    pen.setWidthF(hot ? 2.5 : 1.0);
    if (!confirmed)
        pen.setDashPattern(hot ? QList<qreal>{4.0, 3.0} : QList<qreal>{5.0, 4.0});
    return pen;
}

} // namespace

CutColumns::Mapping SignalChart::frameMapping() const
{
    const QRectF p = plotRect();
    const double first = mAxisX->min(), span = mAxisX->max() - mAxisX->min();
    return {first, p.left(), span > 0 ? p.width() / span : 0.0};
}

std::pair<int, int> SignalChart::framesIn(const QRectF &rect) const
{
    const double margin = kStripMargin * mRange.span() / std::max(1.0, plotRect().width());
    const double a = std::max(mRange.first(), frameAtX(rect.left())) - margin;
    const double b = std::min(mRange.last(), frameAtX(rect.right())) + margin;
    return {int(std::floor(std::max(0.0, a))), int(std::ceil(b))};
}

void SignalChart::updateColumns(double frameA, double frameB)
{
    if (frameA < 0 || frameB < 0)
        return;
    const QRectF p = plotRect();
    // Clamped: a frame far outside a zoomed-in view must not make a huge rect.
    const double lo = p.left() - kStripMargin, hi = p.right() + kStripMargin;
    const double xa = std::clamp(xOfFrame(std::min(frameA, frameB)), lo, hi);
    const double xb = std::clamp(xOfFrame(std::max(frameA, frameB)), lo, hi);
    viewport()->update(
        QRectF(xa - kStripMargin, p.top() - 2, xb - xa + 2 * kStripMargin, p.height() + 4).toAlignedRect());
}

void SignalChart::updateLabelStrip(double frameA, double frameB)
{
    const QRectF p = plotRect();
    const double xa = std::max(p.left(), xOfFrame(std::min(frameA, frameB))) - 1;
    const double xb = std::min(p.right(), xOfFrame(std::max(frameA, frameB))) + 1;
    if (xb > xa)
        viewport()->update(QRectF(xa, p.top() - 1, xb - xa, kLabelStripHeight + 2).toAlignedRect());
}

void SignalChart::drawBackground(QPainter *painter, const QRectF &rect)
{
    painter->fillRect(rect, kPanel);
    const QRectF plot = plotRect();
    painter->fillRect(plot, kPlot);
    if (mDocument && mDocument->frameCount() > 0) {
        const auto [first, last] = framesIn(rect);
        paintBands(painter, plot, first, last);
    }
    // The curves, grid, axes and legend over the bands, from the cache.
    mSceneLayer.draw(painter, scene(), mapToScene(viewport()->rect()).boundingRect(), devicePixelRatioF(), renderHints(),
                     [this](QPainter *p) { mCurves.paint(p, plotRect(), mAxisX->min(), mAxisX->max(), mAxisY->min(), mAxisY->max()); });
}

void SignalChart::drawItems(QPainter *, int, QGraphicsItem *[], const QStyleOptionGraphicsItem[])
{
    // Drawn by drawBackground() from SceneLayer.
}

void SignalChart::paintBands(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame)
{
    const int count = mDocument->clipCount();
    const CutList &cuts = mDocument->cutList();
    painter->save();
    painter->setClipRect(plot, Qt::IntersectClip);
    // Whole pixel columns: at fit-all thousands of clips share the columns, and a
    // column belongs to the clip that covers its centre (aligned fills are also the
    // raster engine's fast path).
    const QRect rows(0, int(std::floor(plot.top())), 0, int(std::ceil(plot.bottom()) - std::floor(plot.top())));
    for (int i = std::max(0, mDocument->clipAt(firstFrame)); i < count; ++i) {
        const int first = i == 0 ? 0 : cuts.cut(i - 1).frame;
        if (first > lastFrame)
            break;
        const int last = i == count - 1 ? mDocument->frameCount() - 1 : cuts.cut(i).frame - 1;
        const int x0 = int(std::lround(xOfFrame(first)));
        const int x1 = int(std::lround(xOfFrame(last + 1)));
        if (x1 <= x0)
            continue;
        const ClipAttributes &attr = cuts.clipAttributes(i);
        const QRect band(x0, rows.top(), x1 - x0, rows.height());
        painter->fillRect(band, bandColor(attr.label, i, attr.excluded, i == mSelectedClip));
        if (attr.excluded)
            painter->fillRect(band, QBrush(QColor(0, 0, 0, 90), Qt::BDiagPattern));
        if (i == mSelectedClip) {
            // A frame in the selection colour: the tint alone is too faint to find the selected clip.
            const int edge = 2;
            const int top = rows.top() + kLabelStripHeight;
            painter->fillRect(QRect(x0, top, x1 - x0, edge), kSelection);
            painter->fillRect(QRect(x0, rows.bottom() - edge + 1, x1 - x0, edge), kSelection);
        }
    }
    LoopBrackets::paintTint(painter, cuts, frameMapping(), plot, firstFrame, lastFrame);
    painter->restore();
}

void SignalChart::drawForeground(QPainter *painter, const QRectF &rect)
{
    const QRectF plot = plotRect();
    if (!mDocument || mDocument->frameCount() == 0 || plot.width() < 2) {
        if (!mDocument || mDocument->frameCount() == 0) {
            painter->setPen(QColor(0x8a, 0x90, 0x99));
            // The menu path and key of the File menu's action, and every format a take can be read from.
            painter->drawText(plot, Qt::AlignCenter | Qt::TextWordWrap,
                              tr("Open a take with File \u25b8 Open Take(s)\u2026 (%1), or drop a motion file or a project here.\n"
                                 "Takes are read from BVH, ASF/AMC, FBX, glTF and Collada files.")
                                  .arg(QKeySequence(QKeySequence::Open).toString(QKeySequence::NativeText)));
        }
        return;
    }
    painter->save();
    painter->setClipRect(plot.adjusted(-1, -1, 1, 1), Qt::IntersectClip);
    const auto [first, last] = framesIn(rect);
    paintLabels(painter, plot, first, last);
    QFont loopFont = font();
    loopFont.setPointSizeF(loopFont.pointSizeF() * 0.85);
    LoopBrackets::paintBrackets(painter, mDocument->cutList(), frameMapping(), LoopBrackets::strip(plot, kLabelStripHeight), first, last,
                                loopFont);
    paintSelectedRange(painter, plot);
    paintRejected(painter, plot, first, last);
    paintCuts(painter, plot, first, last);
    paintPlayhead(painter, plot);
    painter->restore();
}

void SignalChart::paintLabels(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame)
{
    // Clip labels (or numbers) on a darkened strip so curves do not clutter them.
    const CutList &cuts = mDocument->cutList();
    const int count = mDocument->clipCount();
    const QRectF strip(plot.left(), plot.top(), plot.width(), kLabelStripHeight);
    painter->fillRect(strip, QColor(0x12, 0x13, 0x16, 200));
    QFont labelFont = font();
    labelFont.setPointSizeF(labelFont.pointSizeF() * 0.9);
    painter->setFont(labelFont);
    const QFontMetricsF fm(labelFont);
    QFont suggestionFont = labelFont;
    suggestionFont.setItalic(true);
    const QFontMetricsF suggestionMetrics(suggestionFont);
    for (int i = std::max(0, mDocument->clipAt(firstFrame)); i < count; ++i) {
        const int first = i == 0 ? 0 : cuts.cut(i - 1).frame;
        if (first > lastFrame)
            break;
        const int last = i == count - 1 ? mDocument->frameCount() - 1 : cuts.cut(i).frame - 1;
        const double x0 = std::max(plot.left(), xOfFrame(first));
        const double x1 = std::min(plot.right(), xOfFrame(last + 1));
        const ClipAttributes &attr = cuts.clipAttributes(i);
        QColor swatch = clipColor(attr.label, i).lighter(170);
        if (i == mSelectedClip) {
            QColor tint = kSelection;
            tint.setAlpha(90);
            painter->fillRect(QRectF(x0, strip.top(), x1 - x0, strip.height()), tint);
            swatch = QColor(0xff, 0xff, 0xff);
        }
        painter->fillRect(QRectF(x0, strip.bottom() - 3, x1 - x0, 3), clipColor(attr.label, i).lighter(140));
        const double avail = x1 - x0 - 8;
        if (avail > 10) {
            // An unlabelled clip shows the library's suggestion as the Clips list does: grey
            // italics with a question mark, so it never reads as a label the user set.
            const SuggestedLabel *suggestion = attr.label.isEmpty() ? mDocument->suggestionFor(i) : nullptr;
            const QString text = clipStripText(i);
            painter->setPen(attr.excluded || suggestion ? QColor(0x9a, 0x9a, 0x9a) : swatch);
            painter->setFont(suggestion ? suggestionFont : labelFont);
            const QString elided = (suggestion ? suggestionMetrics : fm).elidedText(text, Qt::ElideRight, avail);
            painter->drawText(QRectF(x0 + 4, strip.top(), avail, strip.height() - 3),
                              Qt::AlignVCenter | Qt::AlignLeft, elided);
        }
    }
}

QString SignalChart::clipStripText(int clipIndex) const
{
    if (!mDocument || clipIndex < 0 || clipIndex >= mDocument->clipCount())
        return {};
    const QString &label = mDocument->cutList().clipAttributes(clipIndex).label;
    if (!label.isEmpty())
        return tr("%1 %2").arg(clipIndex + 1).arg(label);
    if (const SuggestedLabel *suggestion = mDocument->suggestionFor(clipIndex))
        return tr("%1 %2?", "clip number and the label suggested for it").arg(clipIndex + 1).arg(suggestion->label);
    return QString::number(clipIndex + 1);
}

void SignalChart::paintSelectedRange(QPainter *painter, const QRectF &plot)
{
    if (!hasSelectedRange())
        return;
    const double x0 = CutColumns::columnCentre(xOfFrame(mRangeFirst));
    const double x1 = std::max(x0 + 1, CutColumns::columnCentre(xOfFrame(mRangeLast + 1)));
    QColor fill = kRange;
    fill.setAlpha(60);
    painter->fillRect(QRectF(x0, plot.top(), x1 - x0, plot.height()), fill);
    QPen pen(kRange);
    pen.setCosmetic(true);
    pen.setWidthF(1.5);
    painter->setPen(pen);
    const QLineF edges[] = {{x0, plot.top(), x0, plot.bottom()}, {x1, plot.top(), x1, plot.bottom()}};
    painter->drawLines(edges, 2);
}

void SignalChart::paintCuts(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame)
{
    const double top = plot.top() + kLabelStripHeight;
    const int selected = selectedCutFrame();
    mColumns.build(mDocument->cutList(), firstFrame, lastFrame, frameMapping(), top, plot.bottom(), selected,
                   mHoverCut);
    // One call per kind; confirmed (solid) over candidates (dashed) where they share a column.
    if (!mColumns.candidates().empty()) {
        painter->setPen(cutPen(false, false));
        painter->drawLines(mColumns.candidates().data(), int(mColumns.candidates().size()));
    }
    if (!mColumns.confirmed().empty()) {
        // Twice, a pixel apart: confirmed cuts read as bolder than candidates.
        painter->setPen(cutPen(true, false));
        painter->drawLines(mColumns.confirmed().data(), int(mColumns.confirmed().size()));
        painter->translate(1, 0);
        painter->drawLines(mColumns.confirmed().data(), int(mColumns.confirmed().size()));
        painter->translate(-1, 0);
    }
    // The hovered and the selected cut on top, thicker, with a handle: the grab point. The
    // selected one is in the selection colour with a filled handle; a hovered one keeps its
    // own colour with a glow and an open handle, so the two never look alike.
    for (int frame : {mHoverCut == selected ? -1 : mHoverCut, selected}) {
        const int index = frame >= firstFrame && frame <= lastFrame ? mDocument->indexOfCut(frame) : -1;
        if (index < 0)
            continue;
        const bool isSelected = frame == selected;
        QPen pen = cutPen(mDocument->cut(index).isConfirmed(), true);
        if (isSelected)
            pen.setColor(kSelection);
        const double x = CutColumns::columnCentre(xOfFrame(frame));
        if (!isSelected) {
            QColor glow = pen.color();
            glow.setAlpha(70);
            painter->fillRect(QRectF(x - 4, top, 8, plot.bottom() - top), glow);
        }
        painter->setPen(pen);
        painter->drawLine(QPointF(x, top), QPointF(x, plot.bottom()));
        QPainterPath handle;
        handle.moveTo(x - 5, top);
        handle.lineTo(x + 5, top);
        handle.lineTo(x, top + 7);
        handle.closeSubpath();
        if (isSelected) {
            painter->fillPath(handle, pen.color());
        } else {
            QPen outline(pen.color());
            outline.setCosmetic(true);
            painter->strokePath(handle, outline);
        }
    }
}

void SignalChart::paintRejected(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame)
{
    if (!mShowRejected)
        return;
    const std::vector<int> &rejected = mDocument->rejectedFrames();
    auto it = std::lower_bound(rejected.begin(), rejected.end(), firstFrame);
    if (it == rejected.end() || *it > lastFrame)
        return;
    // A dotted grey line with a cross at the bottom: where a proposed cut was turned down.
    QPen pen(QColor(0x9a, 0xa3, 0xad), 1.0, Qt::DotLine);
    const double top = plot.top() + kLabelStripHeight;
    for (; it != rejected.end() && *it <= lastFrame; ++it) {
        const double x = CutColumns::columnCentre(xOfFrame(*it));
        painter->setPen(pen);
        painter->drawLine(QPointF(x, top), QPointF(x, plot.bottom() - 10));
        painter->setPen(QPen(pen.color(), 1.5));
        painter->drawLine(QPointF(x - 4, plot.bottom() - 8), QPointF(x + 4, plot.bottom()));
        painter->drawLine(QPointF(x + 4, plot.bottom() - 8), QPointF(x - 4, plot.bottom()));
    }
}

void SignalChart::paintPlayhead(QPainter *painter, const QRectF &plot)
{
    const double tol = mRange.span() / std::max(1.0, plot.width());
    if (mPlayhead < mRange.first() - tol || mPlayhead > mRange.last() + tol)
        return;
    const double x = CutColumns::columnCentre(xOfFrame(mPlayhead));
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

} // namespace mocapcut
