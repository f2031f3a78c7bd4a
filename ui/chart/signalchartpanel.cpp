// SPDX-License-Identifier: GPL-3.0-or-later
#include "signalchartpanel.h"

#include "chartoverview.h"
#include "icons.h"
#include "keynames.h"
#include "signalchart.h"

#include <QAction>
#include <QEvent>
#include <QLabel>
#include <QToolBar>
#include <QVBoxLayout>

namespace mocapcut {

SignalChartPanel::SignalChartPanel(QWidget *parent)
    : QWidget(parent)
    , mChart(new SignalChart(this))
    , mToolBar(new QToolBar(this))
    , mLegend(new QLabel(this))
{
    setObjectName(QStringLiteral("signalChartPanel"));
    mToolBar->setIconSize(QSize(16, 16));
    mToolBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    mChart->fitAllAction()->setIcon(uiIcon("fit"));
    mChart->boneAnglesAction()->setIcon(uiIcon("bones"));
    mChart->snapAction()->setIcon(uiIcon("detect"));
    mToolBar->addAction(mChart->fitAllAction());
    mToolBar->addSeparator();
    mToolBar->addAction(mChart->rawSignalAction());
    mToolBar->addAction(mChart->boneAnglesAction());
    mToolBar->addAction(mChart->snapAction());
    mToolBar->addAction(mChart->showRejectedAction());
    auto *spacer = new QWidget(mToolBar);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    mToolBar->addWidget(spacer);
    mLegend->setTextFormat(Qt::RichText);
    mToolBar->addWidget(mLegend);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(mToolBar);
    layout->addWidget(mChart, 1);
    mOverview = new ChartOverview(mChart, this);
    layout->addWidget(mOverview);
    retranslateUi();
}

void SignalChartPanel::addBanner(QWidget *banner)
{
    auto *layout = static_cast<QVBoxLayout *>(this->layout());
    layout->insertWidget(layout->indexOf(mChart), banner);
}

void SignalChartPanel::retranslateUi()
{
    // Legend for what the chart's lines mean (the series legend covers the curves).
    mLegend->setText(tr("<span style='color:#f2b13a'>\u2506</span> candidate &nbsp; "
                        "<span style='color:#eef0f3'>\u2502</span> confirmed &nbsp; "
                        "<span style='color:#ff4f4f'>\u25bc</span> playhead &nbsp;&nbsp;"));
    mLegend->setToolTip(tr("Drag a cut to move it (Shift: no snapping, Esc: cancel), double click to insert, "
                           "%1 to delete, %2 to confirm, %3/%4 to jump between cuts; "
                           "wheel zooms, dragging the background pans, Shift+dragging it selects a range "
                           "(right click it to find similar motions)")
                            .arg(keyName(Qt::Key_Delete), keyName(Qt::Key_Enter), keyName(Qt::CTRL | Qt::Key_Left),
                                 keyName(Qt::CTRL | Qt::Key_Right)));
}

void SignalChartPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace mocapcut
