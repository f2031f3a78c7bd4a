// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut::cli {

/**
 * Columns of the CLI's text tables. QString::arg(s, width) pads by UTF-16 code
 * units, but a terminal shows a Chinese character two columns wide, so translated
 * headers would push every later column out of line. These pad by display columns.
 */

/** Terminal columns taken by text: East Asian wide/fullwidth characters 2, combining marks 0, others 1. */
int displayWidth(const QString &text);

/**
 * text padded with spaces to fieldWidth display columns, like QString::arg(text, fieldWidth):
 * positive = right-aligned, negative = left-aligned. Longer text is returned unchanged.
 */
QString padToWidth(const QString &text, int fieldWidth);

} // namespace mocapcut::cli
