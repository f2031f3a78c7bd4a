// SPDX-License-Identifier: GPL-3.0-or-later
#include "textfieldkeysfilter.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace mocapcut {

namespace {
bool isCutEditKey(const QKeyEvent *key)
{
    // With Ctrl, Alt or Meta the keys are no text: they stay window commands.
    if (key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier))
        return false;
    switch (key->key()) {
    case Qt::Key_I:
    case Qt::Key_Insert:
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
    case Qt::Key_Return:
    case Qt::Key_Enter:
        return true;
    default:
        return false;
    }
}

bool isEditableTextField(const QWidget *w)
{
    if (const auto *edit = qobject_cast<const QLineEdit *>(w))
        return !edit->isReadOnly();
    if (const auto *edit = qobject_cast<const QTextEdit *>(w))
        return !edit->isReadOnly();
    if (const auto *edit = qobject_cast<const QPlainTextEdit *>(w))
        return !edit->isReadOnly();
    if (const auto *spin = qobject_cast<const QAbstractSpinBox *>(w))
        return !spin->isReadOnly();
    if (const auto *combo = qobject_cast<const QComboBox *>(w))
        return combo->isEditable();
    return false;
}
} // namespace

bool TextFieldKeysFilter::textFieldTakes(const QWidget *widget, const QKeyEvent *key)
{
    return widget && isCutEditKey(key) && isEditableTextField(widget);
}

bool TextFieldKeysFilter::eventFilter(QObject *watched, QEvent *event)
{
    // A text edit's focus widget is its viewport's parent; the override goes to the focus widget.
    if (event->type() == QEvent::ShortcutOverride && watched->isWidgetType()
        && textFieldTakes(static_cast<QWidget *>(watched), static_cast<QKeyEvent *>(event))) {
        event->accept();
        return true;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace mocapcut
