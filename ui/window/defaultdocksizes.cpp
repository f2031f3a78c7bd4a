// SPDX-License-Identifier: GPL-3.0-or-later
#include "defaultdocksizes.h"

#include "playback/transportbar.h"

#include <QAbstractItemView>
#include <QDockWidget>
#include <QEvent>
#include <QHeaderView>
#include <QLayout>
#include <QMainWindow>
#include <QScrollBar>
#include <QStyle>
#include <QTabBar>
#include <QTimer>

#include <algorithm>

namespace mocapcut {

DefaultDockSizes::DefaultDockSizes(QMainWindow *window, const Docks &docks, QAbstractItemView *takesView)
    : QObject(window)
    , mWindow(window)
    , mDocks(docks)
    , mTakesView(takesView)
{
}

void DefaultDockSizes::apply()
{
    if (mWindow->isVisible()) {
        applyNow();
        return;
    }
    if (!mPending)
        mWindow->installEventFilter(this);
    mPending = true;
}

bool DefaultDockSizes::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == mWindow && event->type() == QEvent::Show && mPending) {
        mPending = false;
        mWindow->removeEventFilter(this);
        // After the show has laid the window out at its size.
        QTimer::singleShot(0, this, &DefaultDockSizes::applyNow);
    }
    return QObject::eventFilter(watched, event);
}

int DefaultDockSizes::takesHeightFor(int rows) const
{
    // What the dock needs besides the rows (title, filter, progress, header, frame), as laid out
    // now; and the sideways scroll bar a narrower column shows.
    const QScrollBar *sideways = mTakesView->horizontalScrollBar();
    const int overhead = mDocks.takes->height() - mTakesView->viewport()->height()
        + (sideways->isVisible() ? 0 : sideways->sizeHint().height());
    int row = mTakesView->model() && mTakesView->model()->rowCount() > 0 ? mTakesView->sizeHintForRow(0) : -1;
    if (row <= 0)
        row = mTakesView->fontMetrics().height() + 4;
    return overhead + rows * row;
}

int DefaultDockSizes::tabBarHeight(const QDockWidget *dock) const
{
    // A tabbed dock shares its place with the window's tab bar below it.
    for (const QTabBar *bar : mWindow->findChildren<QTabBar *>()) {
        if (!bar->isVisible())
            continue;
        for (int i = 0; i < bar->count(); ++i)
            if (bar->tabText(i) == dock->windowTitle())
                return bar->sizeHint().height();
    }
    return 0;
}

void DefaultDockSizes::applyNow()
{
    const int separator = mWindow->style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, mWindow);
    // The docks' area: from the top of the player row to the bottom of the chart.
    const int area = mDocks.chart->geometry().bottom() - mDocks.player->geometry().top() + 1;
    const int width = mDocks.chart->width();

    // Heights: the left column needs the Detection panel's controls and kTakeRows takes; the chart
    // gets 45 % of the height when that leaves the column enough, else what the column leaves.
    const int detection = mDocks.detection->sizeHint().height() + tabBarHeight(mDocks.detection);
    const int takes = takesHeightFor(kTakeRows);
    const int chartMinimum = mDocks.chart->minimumSizeHint().height();
    int top = std::max(takes + separator + detection, area - separator - area * 45 / 100);
    top = std::min(top, area - separator - chartMinimum);
    const int chart = area - separator - top;
    const int history = std::clamp(top * 22 / 100, 90, 180) + tabBarHeight(mDocks.history);

    // Widths: the clip list all its columns, the takes theirs while the player keeps a third and,
    // where the window allows, its whole transport (the time with the frame).
    const auto *transport = mDocks.player->findChild<TransportBar *>();
    const int playerMinimum = std::max(width * 34 / 100, transport ? transport->sizeHint().width() : 0);
    const int clips = std::min(mDocks.clips->sizeHint().width(), width * 40 / 100);
    const int detectionMinimum = mDocks.detection->minimumSizeHint().width();
    const int room = width - playerMinimum - clips - 2 * separator;
    const int left = std::max(detectionMinimum, std::min(mDocks.takes->sizeHint().width(), room));

    // The player takes what the columns leave (the central widget below it is as wide).
    mWindow->resizeDocks({mDocks.takes, mDocks.clips}, {left, clips}, Qt::Horizontal);
    // Both: the central widget takes no space, so the layout shares any slack between the two.
    mWindow->resizeDocks({mDocks.player, mDocks.chart}, {top, chart}, Qt::Vertical);
    mWindow->resizeDocks({mDocks.takes, mDocks.detection}, {top - separator - detection, detection}, Qt::Vertical);
    mWindow->resizeDocks({mDocks.clips, mDocks.history}, {top - separator - history, history}, Qt::Vertical);
}

} // namespace mocapcut
