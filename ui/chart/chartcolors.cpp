// SPDX-License-Identifier: GPL-3.0-or-later
#include "chartcolors.h"

#include "clippalette.h"

#include <algorithm>
#include <cmath>

namespace mocapcut::chartcolors {

QColor bandColor(const QString &label, int clipIndex, bool excluded, bool selected)
{
    QColor c = clipColor(label, clipIndex);
    c.setAlpha(excluded ? 70 : 150);
    c = over(c, kPlot);
    if (selected) {
        QColor s = kSelection;
        s.setAlpha(40);
        c = over(s, c);
    }
    return c;
}

double relativeLuminance(const QColor &c)
{
    auto channel = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    const QColor rgb = c.toRgb();
    return 0.2126 * channel(rgb.redF()) + 0.7152 * channel(rgb.greenF()) + 0.0722 * channel(rgb.blueF());
}

double contrastRatio(const QColor &a, const QColor &b)
{
    const double la = relativeLuminance(a), lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

} // namespace mocapcut::chartcolors
