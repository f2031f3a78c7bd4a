// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QKeyEvent;
class QWidget;

namespace mocapcut {

/**
 * Lets a focused text field keep the keys of the window-wide cut edits. Insert Cut (I, Ins),
 * Delete Selected Cut (Del, Backspace) and Confirm Selected Cut (Enter) work wherever the focus
 * is in the window (the 3D player, the clip list), but typing a label or a number needs them:
 * Enter commits the label editor or a spin box, Del and Backspace delete text. Installed on the
 * application; it accepts the ShortcutOverride of those keys when an editable line edit, text
 * edit, spin box or editable combo box has the focus, so Qt delivers them to it as key presses.
 */
class TextFieldKeysFilter : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /** An editable text field that wants key for itself. */
    static bool textFieldTakes(const QWidget *widget, const QKeyEvent *key);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
};

} // namespace mocapcut
