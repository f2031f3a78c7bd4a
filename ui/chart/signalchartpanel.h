// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QToolBar;
QT_END_NAMESPACE

namespace mocapcut {

class ChartOverview;
class SignalChart;

/** The chart dock's contents: a slim tool row (fit, curves, snapping, legend) above the chart. */
class SignalChartPanel : public QWidget {
    Q_OBJECT
public:
    explicit SignalChartPanel(QWidget *parent = nullptr);
    SignalChart *chart() const { return mChart; }
    QToolBar *toolBar() const { return mToolBar; }
    /** The overview strip under the chart (visible while the chart is zoomed in). */
    ChartOverview *overview() const { return mOverview; }
    /** Puts a strip (e.g. the review bar) between the tool row and the chart; it shows and hides itself. */
    void addBanner(QWidget *banner);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    SignalChart *mChart;
    QToolBar *mToolBar;
    QLabel *mLegend;
    ChartOverview *mOverview = nullptr;
};

} // namespace mocapcut
