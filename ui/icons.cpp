// SPDX-License-Identifier: GPL-3.0-or-later
#include "icons.h"

#include <QString>

// Q_INIT_RESOURCE must be used outside a namespace; a static library's
// resources are only linked in when something references them like this.
static void initIconResources()
{
    Q_INIT_RESOURCE(icons);
}

namespace mocapcut {

QIcon uiIcon(const char *name)
{
    static const bool initialised = [] {
        initIconResources();
        return true;
    }();
    Q_UNUSED(initialised);
    return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name)));
}

} // namespace mocapcut
