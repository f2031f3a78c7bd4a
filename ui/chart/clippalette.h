#pragma once

#include <QColor>
#include <QString>

namespace mocapcut {

/**
 * Colour of a clip band in the chart and of its swatch in the clip list. Clips
 * with the same label share a hue, so repeated actions are recognisable along
 * the take; unlabelled clips alternate between two neutral tones by index.
 */
QColor clipColor(const QString &label, int clipIndex);

} // namespace mocapcut
