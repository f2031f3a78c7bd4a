// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryprogress.h"

#include "library/libraryproposer.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

#include <algorithm>

namespace mocapcut {

LibraryProgress::LibraryProgress(LibraryProposer *proposer, QWidget *parent)
    : QWidget(parent)
    , mProposer(proposer)
{
    setObjectName(QStringLiteral("libraryProgress"));
    mText = new QLabel(this);
    mBar = new QProgressBar(this);
    mBar->setObjectName(QStringLiteral("libraryProgressBar"));
    mBar->setMaximumWidth(140);
    mBar->setMaximumHeight(fontMetrics().height() + 2);
    mBar->setTextVisible(false);
    mCancel = new QToolButton(this);
    mCancel->setObjectName(QStringLiteral("libraryCancel"));
    mCancel->setAutoRaise(true);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mText);
    layout->addWidget(mBar);
    layout->addWidget(mCancel);
    connect(mCancel, &QToolButton::clicked, proposer, &LibraryProposer::cancel);
    connect(proposer, &LibraryProposer::progressChanged, this, &LibraryProgress::showProgress);
    connect(proposer, &LibraryProposer::busyChanged, this, [this](bool busy) {
        setVisible(busy);
        showProgress(mProposer->progressDone(), mProposer->progressTotal());
    });
    retranslateUi();
    setVisible(proposer->isBusy());
}

void LibraryProgress::retranslateUi()
{
    mText->setText(tr("Learning from this project\u2026"));
    mCancel->setText(tr("Cancel"));
    mCancel->setToolTip(tr("Stop learning proposals; the takes keep the ones they have"));
}

void LibraryProgress::showProgress(int done, int total)
{
    // Unknown total (the first poll has not come yet): a busy indicator.
    mBar->setRange(0, total > 0 ? total : 0);
    if (total > 0)
        mBar->setValue(std::min(done, total));
}

void LibraryProgress::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace mocapcut
