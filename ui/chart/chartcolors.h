// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>

namespace mocapcut::chartcolors {

// The signal chart's colours, in one place so tests can check their contrast
// (non-text contrast >= 3:1 against every band they are drawn over, WCAG 2.1 §1.4.11).
inline const QColor kPanel(0x23, 0x25, 0x29);
inline const QColor kPlot(0x1b, 0x1d, 0x21);
inline const QColor kCandidate(0xf2, 0xb1, 0x3a);
inline const QColor kConfirmed(0xee, 0xf0, 0xf3);
inline const QColor kPlayhead(0xff, 0x4f, 0x4f);
/** The selected clip's frame, the selected cut and its handle. */
inline const QColor kSelection(0x5c, 0xb8, 0xff);
inline const QColor kRange(0x9e, 0xe6, 0xc4);

/** top composited over an opaque bottom: opaque fills take the raster engine's memfill path. */
inline QColor over(const QColor &top, const QColor &bottom)
{
    const double a = top.alphaF();
    return QColor::fromRgbF(float(top.redF() * a + bottom.redF() * (1 - a)),
                            float(top.greenF() * a + bottom.greenF() * (1 - a)),
                            float(top.blueF() * a + bottom.blueF() * (1 - a)));
}

/** The opaque colour of a clip's band (before the hatching of an excluded clip). */
QColor bandColor(const QString &label, int clipIndex, bool excluded, bool selected);

/** WCAG 2.1 relative luminance of an sRGB colour (0 black .. 1 white). */
double relativeLuminance(const QColor &c);
/** WCAG 2.1 contrast ratio of two colours, 1 .. 21. */
double contrastRatio(const QColor &a, const QColor &b);

} // namespace mocapcut::chartcolors
