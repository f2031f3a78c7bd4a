// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>

QT_BEGIN_NAMESPACE
class QApplication;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * The editor's look: Fusion with a dark palette (as in Blender or
 * MotionBuilder) so the 3D view and the chart are the brightest things on
 * screen, plus a little styling for dock titles and tables.
 */
void applyEditorTheme(QApplication &app);

/** Outline of check boxes and other indicators: at least 3:1 against the window and base colours. */
QColor indicatorBorderColor();

} // namespace mocapcut
