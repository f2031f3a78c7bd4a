// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QString>

namespace mocapcut {

/**
 * Colour of a clip band in the chart and of its swatch in the clip list. The hue
 * comes from the label text (labelHash()), never from the clip's position, so a label
 * keeps its colour when clips are added, removed or reordered; a label whose hue another
 * label of this run already has takes the next free one, so up to ten labels all differ.
 * Unlabelled clips alternate between two neutral tones by index.
 */
QColor clipColor(const QString &label, int clipIndex);
/** Stable hash of a label (trimmed, case-folded): FNV-1a of its UTF-8. */
quint32 labelHash(const QString &label);

} // namespace mocapcut
