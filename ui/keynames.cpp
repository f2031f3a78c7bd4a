// SPDX-License-Identifier: GPL-3.0-or-later
#include "keynames.h"

#include <QStringList>

namespace mocapcut {

QString keyName(const QKeySequence &key)
{
    return key.toString(QKeySequence::NativeText);
}

QString keyNames(const QList<QKeySequence> &keys)
{
    QStringList names;
    for (const QKeySequence &k : keys)
        names << keyName(k);
    // As the shortcuts dialog lists an action's keys, in every language.
    return names.join(QStringLiteral(", "));
}

} // namespace mocapcut
