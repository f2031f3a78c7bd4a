// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cutcolumns.h"

#include <QColor>
#include <QRectF>
#include <QString>

class QFont;
class QPainter;

namespace mocapcut {

class CutList;

/**
 * How the signal chart shows the clips' loop ranges (Make Loop): a faint tint of the loop's
 * frames under the curves, and over them a bracket just below the label strip, from the
 * loop's first frame to its last, with ticks at both ends and, where it fits, its frames
 * ("Loop 272–404"). The colour is used by nothing else on the chart; the truth markers keep
 * the bottom strip. Painting and hit tests look only at the clips in the frames asked for.
 */
class LoopBrackets {
public:
    /** The colour of the tint and the brackets. */
    static const QColor &color();
    /** The strip the brackets are drawn in (scene coordinates), given the plot and the label strip's height. */
    static QRectF strip(const QRectF &plot, double labelStripHeight);

    /** The loop frames of clips in [firstFrame, lastFrame], tinted (under the curves). */
    static void paintTint(QPainter *painter, const CutList &cuts, const CutColumns::Mapping &map, const QRectF &plot,
                          int firstFrame, int lastFrame);
    /** The brackets in strip (over the curves). */
    static void paintBrackets(QPainter *painter, const CutList &cuts, const CutColumns::Mapping &map, const QRectF &strip,
                              int firstFrame, int lastFrame, const QFont &font);

    /** The clip whose loop bracket covers scene x (within a pixel or two), or -1. */
    static int clipAt(const CutList &cuts, const CutColumns::Mapping &map, double x);
    /** The tooltip of clip's loop bracket (translated; frameTime gives its seconds). */
    static QString toolTip(const CutList &cuts, int clip, double frameTime);
};

} // namespace mocapcut
