// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QIcon>

namespace mocapcut {

/** One of the editor's SVG icons (resources/icons/<name>.svg, compiled into ui/icons.qrc). */
QIcon uiIcon(const char *name);

} // namespace mocapcut
