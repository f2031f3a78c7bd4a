// SPDX-License-Identifier: GPL-3.0-or-later
#include "reviewbar.h"

#include "keynames.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <cmath>

namespace mocapcut {

ReviewBar::ReviewBar(QWidget *parent)
    : QFrame(parent)
    , mProgress(new QLabel(this))
    , mItem(new QLabel(this))
    , mConfidence(new QLabel(this))
    , mKeys(new QLabel(this))
    , mAccept(new QToolButton(this))
    , mReject(new QToolButton(this))
    , mNext(new QToolButton(this))
    , mEnd(new QToolButton(this))
{
    setObjectName(QStringLiteral("reviewBar"));
    setFrameShape(QFrame::StyledPanel);
    // The accent of the window's theme: a review is a mode, and it should look like one.
    setAutoFillBackground(true);
    setBackgroundRole(QPalette::AlternateBase);
    mProgress->setObjectName(QStringLiteral("reviewProgress"));
    mItem->setObjectName(QStringLiteral("reviewItem"));
    mConfidence->setObjectName(QStringLiteral("reviewConfidence"));
    mKeys->setObjectName(QStringLiteral("reviewKeys"));
    QFont bold = mProgress->font();
    bold.setBold(true);
    mProgress->setFont(bold);
    mKeys->setForegroundRole(QPalette::PlaceholderText);
    mAccept->setObjectName(QStringLiteral("reviewAccept"));
    mReject->setObjectName(QStringLiteral("reviewReject"));
    mNext->setObjectName(QStringLiteral("reviewNext"));
    mEnd->setObjectName(QStringLiteral("reviewEnd"));
    // The buttons must not take the keyboard focus: the keys are the review's.
    for (QToolButton *b : {mAccept, mReject, mNext, mEnd})
        b->setFocusPolicy(Qt::NoFocus);
    connect(mAccept, &QToolButton::clicked, this, &ReviewBar::acceptClicked);
    connect(mReject, &QToolButton::clicked, this, &ReviewBar::rejectClicked);
    connect(mNext, &QToolButton::clicked, this, &ReviewBar::nextClicked);
    connect(mEnd, &QToolButton::clicked, this, &ReviewBar::endClicked);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 3, 8, 3);
    layout->addWidget(mProgress);
    layout->addWidget(mItem);
    layout->addWidget(mConfidence);
    layout->addStretch(1);
    layout->addWidget(mKeys);
    layout->addWidget(mAccept);
    layout->addWidget(mReject);
    layout->addWidget(mNext);
    layout->addWidget(mEnd);
    retranslateUi();
}

void ReviewBar::showItem(int position, int count, const QString &what, double confidence, bool canNudge)
{
    mPosition = position;
    mCount = count;
    mConfidenceValue = confidence;
    mCanNudge = canNudge;
    mItem->setText(what);
    retranslateUi();
}

QString ReviewBar::progressText() const { return mProgress->text(); }
QString ReviewBar::itemText() const { return mItem->text(); }
QString ReviewBar::confidenceText() const { return mConfidence->text(); }

void ReviewBar::retranslateUi()
{
    mProgress->setText(tr("Reviewing %1 of %2").arg(mPosition).arg(mCount));
    mConfidence->setText(tr("confidence %1 %").arg(std::lround(mConfidenceValue * 100.0)));
    mConfidence->setToolTip(tr("How sure the detector was: the learned detector's confidence, or how far the evidence "
                               "clears the detector's threshold. The review shows the least confident first."));
    mKeys->setText(mCanNudge ? tr("A accept \u00b7 R reject \u00b7 %1/%2 nudge (Shift: 10 frames) \u00b7 N next \u00b7 Esc end")
                                   .arg(keyName(Qt::Key_Left), keyName(Qt::Key_Right))
                             : tr("A accept \u00b7 R reject \u00b7 N next \u00b7 Esc end"));
    mAccept->setText(tr("Accept"));
    mAccept->setToolTip(tr("Confirm the cut, or accept the label, and go on (A)"));
    mReject->setText(tr("Reject"));
    mReject->setToolTip(tr("Delete the cut, or dismiss the label, and go on (R)"));
    mNext->setText(tr("Next"));
    mNext->setToolTip(tr("Go on without deciding (N; Shift+N goes back)"));
    mEnd->setText(tr("End Review"));
    mEnd->setToolTip(tr("Stop reviewing (Esc); what you decided stays"));
}

void ReviewBar::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        emit retranslateRequested();
    }
    QFrame::changeEvent(event);
}

} // namespace mocapcut
