// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QKeySequence>
#include <QList>
#include <QString>

namespace mocapcut {

/**
 * A key as the menus show it: QKeySequence::NativeText, translated by Qt ("Shift+Left", in
 * Chinese "Shift+左方向"). Tooltips, hints and the shortcuts dialog name keys through these
 * so that they read the same as the menus in every language.
 */
QString keyName(const QKeySequence &key);
/** Several keys, "Shift+Left, PgUp". */
QString keyNames(const QList<QKeySequence> &keys);

} // namespace mocapcut
