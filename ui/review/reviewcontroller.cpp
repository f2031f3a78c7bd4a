// SPDX-License-Identifier: GPL-3.0-or-later
#include "reviewcontroller.h"

#include "reviewbar.h"

#include "chart/signalchart.h"
#include "document/motiondocument.h"
#include "document/reviewsession.h"
#include "playback/playbackcontroller.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
/** w is the window or inside it (also when it sits in a floating dock of the window). */
bool belongsTo(const QWidget *w, const QWidget *window)
{
    for (; w; w = w->parentWidget())
        if (w == window)
            return true;
    return false;
}

bool isTextInput(const QObject *o)
{
    if (qobject_cast<const QLineEdit *>(o) || qobject_cast<const QTextEdit *>(o) || qobject_cast<const QPlainTextEdit *>(o)
        || qobject_cast<const QAbstractSpinBox *>(o))
        return true;
    const auto *combo = qobject_cast<const QComboBox *>(o);
    return combo && combo->isEditable();
}
} // namespace

ReviewController::ReviewController(SignalChart *chart, PlaybackController *playback, QWidget *window)
    : QObject(window), mChart(chart), mPlayback(playback), mWindow(window), mAction(new QAction(this)), mBar(new ReviewBar(window))
{
    mAction->setObjectName(QStringLiteral("actionReviewProposals"));
    mAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    mBar->hide();
    connect(mAction, &QAction::triggered, this, &ReviewController::start);
    connect(mBar, &ReviewBar::acceptClicked, this, &ReviewController::accept);
    connect(mBar, &ReviewBar::rejectClicked, this, &ReviewController::reject);
    connect(mBar, &ReviewBar::nextClicked, this, &ReviewController::next);
    connect(mBar, &ReviewBar::endClicked, this, &ReviewController::end);
    connect(mBar, &ReviewBar::retranslateRequested, this, [this] {
        if (mSession && !mSession->isFinished())
            showCurrent();
    });
    retranslate();
    updateAction();
}

ReviewController::~ReviewController()
{
    qApp->removeEventFilter(this);
}

void ReviewController::retranslate()
{
    mAction->setText(tr("&Review Proposals"));
    mAction->setToolTip(tr("Step through the take's proposed cuts and labels, least confident first: "
                           "A accepts, R rejects, the arrows nudge a cut, N goes on"));
}

void ReviewController::setDocument(MotionDocument *document)
{
    if (document == mDocument)
        return;
    end();
    mDocument = document;
    updateAction();
}

void ReviewController::updateAction()
{
    mAction->setEnabled(mDocument && mDocument->frameCount() > 0);
}

void ReviewController::start()
{
    if (!mDocument || mDocument->frameCount() == 0)
        return;
    if (mSession)
        end();
    auto session = std::make_unique<ReviewSession>(mDocument);
    if (session->count() == 0 || session->isFinished()) {
        emit statusMessage(tr("Nothing to review: the take has no proposed cut and no suggested label"));
        return;
    }
    mSession = std::move(session);
    mWasLooping = mPlayback->isLooping();
    QUndoStack *stack = mDocument->undoStack();
    mSessionConnections << connect(stack, &QUndoStack::indexChanged, this, [this](int index) {
        if (!mSession)
            return;
        mSession->syncToUndoIndex(index);
        // An undo can bring back a proposal the review went past: show the one it touched.
        if (mSession->isFinished())
            mSession->restart();
        if (!mSession->isFinished())
            showCurrent();
    });
    // A reload replaces the take's cuts, a removed take is gone: the queue no longer describes it.
    mSessionConnections << connect(mDocument, &MotionDocument::aboutToReset, this, &ReviewController::end);
    mSessionConnections << connect(mDocument, &QObject::destroyed, this, &ReviewController::end);
    qApp->installEventFilter(this);
    mBar->show();
    emit activeChanged(true);
    showCurrent();
}

void ReviewController::end()
{
    if (!mSession)
        return;
    for (const auto &c : std::as_const(mSessionConnections))
        disconnect(c);
    mSessionConnections.clear();
    qApp->removeEventFilter(this);
    const ReviewSession &s = *mSession;
    const QString summary = tr("Review ended: %1 accepted, %2 rejected, %3 nudged of %n proposal(s)", nullptr, s.count())
                                .arg(s.countOf(ReviewOutcome::Accepted))
                                .arg(s.countOf(ReviewOutcome::Rejected))
                                .arg(s.countOf(ReviewOutcome::Moved));
    mSession.reset();
    mBar->hide();
    mPlayback->pause();
    mPlayback->setLooping(mWasLooping);
    mPlayback->setRange(-1, -1);
    mChart->clearSelectedRange();
    emit activeChanged(false);
    emit statusMessage(summary);
}

void ReviewController::report(const QString &reason)
{
    if (!reason.isEmpty())
        emit statusMessage(reason);
}

void ReviewController::accept()
{
    if (!mSession || !mDocument)
        return;
    report(mSession->accept().message());
    showCurrent();
}

void ReviewController::reject()
{
    if (!mSession || !mDocument)
        return;
    report(mSession->reject().message());
    showCurrent();
}

void ReviewController::next()
{
    if (!mSession)
        return;
    mSession->next();
    showCurrent();
}

void ReviewController::previous()
{
    if (!mSession)
        return;
    mSession->previous();
    showCurrent();
}

void ReviewController::nudge(int delta)
{
    if (!mSession || !mDocument)
        return;
    report(mSession->nudge(delta).message());
    showCurrent();
}

QString ReviewController::describeCurrent() const
{
    const int i = mSession->current();
    const ReviewItem &item = mSession->item(i);
    const double frameTime = mDocument->frameTime();
    if (item.kind == ReviewItem::Kind::Cut) {
        const QString seconds = QString::number(item.frame * frameTime, 'f', 2);
        return mSession->outcome(i) == ReviewOutcome::Moved ? tr("Cut nudged to frame %1 (%2 s)").arg(item.frame).arg(seconds)
                                                            : tr("Proposed cut at frame %1 (%2 s)").arg(item.frame).arg(seconds);
    }
    const int clip = mSession->clipOfLabel(i);
    const auto [first, last] = mSession->framesOf(i);
    return tr("Suggested label \u201c%1\u201d for clip %2 (frames %3\u2013%4)").arg(item.suggestion.label).arg(clip + 1).arg(first).arg(last);
}

void ReviewController::showCurrent()
{
    if (!mSession)
        return;
    if (!mDocument) {
        end();
        return;
    }
    if (mSession->isFinished()) {
        end();
        return;
    }
    const int i = mSession->current();
    const ReviewItem &item = mSession->item(i);
    const int frames = mDocument->frameCount();
    const double frameTime = mDocument->frameTime() > 0 ? mDocument->frameTime() : 1.0 / 120.0;
    const auto [first, last] = mSession->framesOf(i);
    const int loop = std::max(1, int(std::lround(kLoopSeconds / frameTime)));
    const int around = std::max(loop + 1, int(std::lround(kChartSeconds / frameTime)));
    int loopFirst = first, loopLast = last;
    if (item.kind == ReviewItem::Kind::Cut) {
        loopFirst = std::max(0, first - loop);
        loopLast = std::min(frames - 1, first + loop);
        mChart->setSelectedClip(-1);
        mChart->setVisibleRange(first - around, first + around);
        mChart->setSelectedRange(loopFirst, loopLast);
        mChart->setSelectedCutFrame(first);
    } else {
        const double centre = 0.5 * (first + last);
        const double half = std::max(double(around), 0.5 * (last - first) + loop);
        mChart->setVisibleRange(centre - half, centre + half);
        mChart->setSelectedClip(mSession->clipOfLabel(i));
        mChart->setSelectedCutFrame(-1);
    }
    mPlayback->setLooping(true);
    mPlayback->setRange(loopFirst, loopLast);
    mPlayback->setFrame(loopFirst);
    mChart->setPlayheadFrame(loopFirst);
    mPlayback->play();
    mBar->showItem(i + 1, mSession->count(), describeCurrent(), item.confidence, item.kind == ReviewItem::Kind::Cut);
}

bool ReviewController::handlesKey(const QKeyEvent *key, QObject *target) const
{
    if (!mSession || QApplication::activeModalWidget() || QApplication::activePopupWidget())
        return false;
    const auto *widget = qobject_cast<const QWidget *>(target);
    if (!widget || !belongsTo(widget, mWindow) || isTextInput(widget))
        return false;
    const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;
    switch (key->key()) {
    case Qt::Key_A:
    case Qt::Key_R:
    case Qt::Key_Escape:
        return mods == Qt::NoModifier;
    case Qt::Key_N:
        return mods == Qt::NoModifier || mods == Qt::ShiftModifier;
    case Qt::Key_Left:
    case Qt::Key_Right:
        // A focused slider keeps its arrows (as it does without a review).
        return (mods == Qt::NoModifier || mods == Qt::ShiftModifier) && !qobject_cast<const QAbstractSlider *>(widget);
    default:
        return false;
    }
}

void ReviewController::handleKey(const QKeyEvent *key)
{
    const bool shift = key->modifiers() & Qt::ShiftModifier;
    switch (key->key()) {
    case Qt::Key_A: accept(); break;
    case Qt::Key_R: reject(); break;
    case Qt::Key_Escape: end(); break;
    case Qt::Key_N: shift ? previous() : next(); break;
    case Qt::Key_Left: nudge(shift ? -kNudgeFrames : -1); break;
    case Qt::Key_Right: nudge(shift ? kNudgeFrames : 1); break;
    default: break;
    }
}

bool ReviewController::eventFilter(QObject *watched, QEvent *event)
{
    const QEvent::Type type = event->type();
    if (type == QEvent::ShortcutOverride || type == QEvent::KeyPress) {
        auto *key = static_cast<QKeyEvent *>(event);
        if (handlesKey(key, watched)) {
            // Accepting the override keeps the window's shortcuts (the arrows step the playhead)
            // from taking the key; the key press that follows is the review's.
            event->accept();
            if (type == QEvent::KeyPress)
                handleKey(key);
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace mocapcut
