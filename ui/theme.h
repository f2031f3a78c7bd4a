#pragma once

#include <QtGlobal>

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

} // namespace mocapcut
