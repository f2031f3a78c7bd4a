// SPDX-License-Identifier: GPL-3.0-or-later
#include "sliderkeysfilter.h"

#include <QAbstractSlider>
#include <QKeyEvent>

namespace mocapcut {

namespace {
bool isSliderKey(const QKeyEvent *key)
{
    // With a modifier the keys stay window commands (Shift: jump a second, Ctrl: previous / next cut).
    if (key->modifiers() & ~Qt::KeypadModifier)
        return false;
    switch (key->key()) {
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Home:
    case Qt::Key_End:
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
        return true;
    default:
        return false;
    }
}
} // namespace

bool SliderKeysFilter::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride && qobject_cast<QAbstractSlider *>(watched)
        && isSliderKey(static_cast<QKeyEvent *>(event))) {
        event->accept();
        return true;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace mocapcut
