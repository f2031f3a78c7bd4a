// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

namespace mocapcut {

/**
 * Lets a focused slider keep its own arrow, Home/End and Page keys. The transport's
 * window-wide shortcuts (Left/Right step a frame, Home/End, PgUp/PgDown) would otherwise take
 * them, so pressing Right on the focused sensitivity slider moved the playhead instead of the
 * slider. Installed on the application; it accepts the ShortcutOverride of those keys when a
 * QAbstractSlider has the focus, so Qt delivers them to the slider as key presses.
 */
class SliderKeysFilter : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
};

} // namespace mocapcut
