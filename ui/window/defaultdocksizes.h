// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

QT_BEGIN_NAMESPACE
class QAbstractItemView;
class QDockWidget;
class QMainWindow;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Sizes the docks of the default arrangement for the window as it is, from 1280×720 up: the
 * Takes list shows at least kTakeRows rows under the Detection panel's controls, the clip list
 * has the width of all its columns, the History a few entries, and the player and the signal
 * chart share the rest. Fixed pixel sizes fit one screen only (at 1280×720 they left the Takes
 * list one and a half rows and cut the clip list's durations off).
 *
 * The sizes are measured on the laid-out widgets, so they are applied once the window is shown
 * (apply() before that waits for the first show).
 */
class DefaultDockSizes : public QObject {
    Q_OBJECT
public:
    struct Docks {
        QDockWidget *player = nullptr;
        QDockWidget *chart = nullptr;
        QDockWidget *takes = nullptr;
        QDockWidget *detection = nullptr; ///< below the takes, may be tabbed with others
        QDockWidget *clips = nullptr;
        QDockWidget *history = nullptr;   ///< below the clips
    };
    static constexpr int kTakeRows = 5;

    DefaultDockSizes(QMainWindow *window, const Docks &docks, QAbstractItemView *takesView);

    /** Sizes the docks now when the window is visible, else as soon as it is shown. */
    void apply();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void applyNow();
    int takesHeightFor(int rows) const;
    int tabBarHeight(const QDockWidget *dock) const;

    QMainWindow *mWindow;
    Docks mDocks;
    QAbstractItemView *mTakesView;
    bool mPending = false;
};

} // namespace mocapcut
