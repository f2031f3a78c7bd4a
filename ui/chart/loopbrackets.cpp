// SPDX-License-Identifier: GPL-3.0-or-later
#include "loopbrackets.h"

#include "model/cutlist.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {

constexpr double kBracketHeight = 12.0;  ///< the strip: a bar and the ticks hanging from it
constexpr double kBarHeight = 3.0;
constexpr double kHitSlack = 2.0;        ///< pixels either side of a bracket that still hover it

/** Calls f(clipIndex, loop) for each clip in [firstFrame, lastFrame] whose loop lies inside it. */
template <typename F>
void forEachLoop(const CutList &cuts, int firstFrame, int lastFrame, F f)
{
    if (cuts.frameCount() == 0)
        return;
    for (int i = cuts.clipAt(std::clamp(firstFrame, 0, cuts.frameCount() - 1)); i >= 0 && i < cuts.clipCount(); ++i) {
        const int first = cuts.clipFirst(i);
        if (first > lastFrame)
            break;
        const LoopRange &loop = cuts.clipAttributes(i).loop;
        if (loop.fitsIn(first, cuts.clipLast(i)) && loop.last >= firstFrame && loop.first <= lastFrame)
            f(i, loop);
    }
}

} // namespace

const QColor &LoopBrackets::color()
{
    static const QColor violet(0xc3, 0x8e, 0xff);
    return violet;
}

QRectF LoopBrackets::strip(const QRectF &plot, double labelStripHeight)
{
    return QRectF(plot.left(), plot.top() + labelStripHeight + 2, plot.width(), kBracketHeight);
}

void LoopBrackets::paintTint(QPainter *painter, const CutList &cuts, const CutColumns::Mapping &map, const QRectF &plot,
                             int firstFrame, int lastFrame)
{
    QColor tint = color();
    tint.setAlpha(34);
    forEachLoop(cuts, firstFrame, lastFrame, [&](int, const LoopRange &loop) {
        const double x0 = std::round(map.x(loop.first)), x1 = std::round(map.x(loop.last + 1));
        if (x1 > x0)
            painter->fillRect(QRectF(x0, plot.top(), x1 - x0, plot.height()), tint);
    });
}

void LoopBrackets::paintBrackets(QPainter *painter, const CutList &cuts, const CutColumns::Mapping &map, const QRectF &strip,
                                 int firstFrame, int lastFrame, const QFont &font)
{
    const QFontMetricsF fm(font);
    painter->setFont(font);
    forEachLoop(cuts, firstFrame, lastFrame, [&](int, const LoopRange &loop) {
        const double x0 = CutColumns::columnCentre(map.x(loop.first));
        const double x1 = std::max(x0 + 1, CutColumns::columnCentre(map.x(loop.last + 1)));
        painter->fillRect(QRectF(x0, strip.top(), x1 - x0, kBarHeight), color());
        painter->fillRect(QRectF(x0, strip.top(), 2, strip.height()), color());
        painter->fillRect(QRectF(x1 - 2, strip.top(), 2, strip.height()), color());
        const QString text = loop.cycles > 0
            ? QCoreApplication::translate("LoopBrackets", "Loop %1\u2013%2, %n cycle(s)", nullptr, loop.cycles).arg(loop.first).arg(loop.last)
            : QCoreApplication::translate("LoopBrackets", "Loop %1\u2013%2").arg(loop.first).arg(loop.last);
        const double avail = x1 - x0 - 10;
        if (avail >= fm.horizontalAdvance(text)) {
            painter->setPen(color());
            painter->drawText(QRectF(x0 + 5, strip.top() + kBarHeight, avail, fm.height()), Qt::AlignLeft | Qt::AlignTop, text);
        }
    });
}

int LoopBrackets::clipAt(const CutList &cuts, const CutColumns::Mapping &map, double x)
{
    if (map.pixelsPerFrame <= 0 || cuts.clipCount() == 0)
        return -1;
    const double slack = kHitSlack / map.pixelsPerFrame;
    const double frame = map.first + (x - map.left) / map.pixelsPerFrame;
    int hit = -1;
    forEachLoop(cuts, int(std::floor(frame - slack)), int(std::ceil(frame + slack)), [&](int clip, const LoopRange &loop) {
        if (hit < 0 && frame >= loop.first - slack && frame <= loop.last + 1 + slack)
            hit = clip;
    });
    return hit;
}

QString LoopBrackets::toolTip(const CutList &cuts, int clip, double frameTime)
{
    const LoopRange &loop = cuts.clipAttributes(clip).loop;
    const QString seconds = QString::number(loop.frameCount() * frameTime, 'f', 2);
    if (loop.cycles > 0)
        return QCoreApplication::translate("LoopBrackets", "Loop range of clip %1: frames %2\u2013%3, %n whole cycle(s), %4 s. "
                                                           "Export writes these frames, so the file plays seamlessly on repeat.",
                                           nullptr, loop.cycles)
            .arg(clip + 1).arg(loop.first).arg(loop.last).arg(seconds);
    return QCoreApplication::translate("LoopBrackets", "Loop range of clip %1: frames %2\u2013%3, %4 s. "
                                                       "Export writes these frames, so the file plays seamlessly on repeat.")
        .arg(clip + 1).arg(loop.first).arg(loop.last).arg(seconds);
}

} // namespace mocapcut
