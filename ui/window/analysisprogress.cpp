// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysisprogress.h"

#include "project/takeloader.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>

#include <algorithm>

namespace mocapcut {

AnalysisProgress::AnalysisProgress(TakeLoader *loader, QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("analysisProgress"));
    mText = new QLabel(this);
    mBar = new QProgressBar(this);
    mBar->setMaximumWidth(140);
    mBar->setMaximumHeight(fontMetrics().height() + 2);
    mBar->setTextVisible(false);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mText);
    layout->addWidget(mBar);
    connect(loader, &TakeLoader::analysisProgress, this, &AnalysisProgress::showProgress);
    connect(loader, &TakeLoader::analysisFinished, this, &AnalysisProgress::reset);
    setVisible(false);
}

void AnalysisProgress::reset()
{
    mDone = mTotal = 0;
    setVisible(false);
}

void AnalysisProgress::showProgress(int done, int total)
{
    mDone = done;
    mTotal = total;
    mBar->setRange(0, std::max(total, 1));
    mBar->setValue(std::min(done, std::max(total, 1)));
    retranslateUi();
    setVisible(total > 0 && done < total);
}

void AnalysisProgress::retranslateUi()
{
    const QLocale locale;
    mText->setText(tr("Analysing takes for the feature cache: %1 of %2").arg(locale.toString(mDone), locale.toString(mTotal)));
}

void AnalysisProgress::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace mocapcut
