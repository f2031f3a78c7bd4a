// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * Why the 3D view cannot run here, or an empty string when it can.
 *
 * The skeleton view needs an OpenGL 3.3 core context. Without one (remote X without
 * GLX, a VNC session, a machine without Mesa's drivers, the offscreen platform) Qt
 * crashes flushing a window that holds a QOpenGLWidget whose context failed, so the
 * main window asks first and shows a note in the player instead of the view.
 * The answer is computed once per process (it creates and drops a test context).
 */
QString openGlUnavailableReason();

} // namespace mocapcut
