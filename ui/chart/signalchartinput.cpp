// SPDX-License-Identifier: GPL-3.0-or-later
// Mouse, keyboard and context-menu handling of the signal chart: hit testing
// and the gestures (drag a cut, scrub, pan, select a range), apart from the
// document wiring (signalchart.cpp) and the painting (signalchartpainting.cpp).
#include "signalchart.h"

#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "document/motiondocument.h"
#include "loopbrackets.h"

#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QMenu>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
constexpr double kCutHitPixels = 6.0;
constexpr double kSnapPixels = 10.0;
constexpr double kPanThreshold = 4.0;
} // namespace

// --- hit testing --------------------------------------------------------------

int SignalChart::cutNear(double x) const
{
    if (!mDocument || mDocument->cutCount() == 0)
        return -1;
    const double f = frameAtX(x);
    const double tol = kCutHitPixels * mRange.span() / std::max(1.0, plotRect().width());
    const CutList &cuts = mDocument->cutList();
    const int i = cuts.lowerBound(int(std::floor(f - tol)));
    int best = -1;
    double bestDist = kCutHitPixels + 1;
    for (int k = i; k < cuts.cutCount() && cuts.cut(k).frame <= f + tol + 1; ++k) {
        const double d = std::abs(xOfFrame(cuts.cut(k).frame) - x);
        if (d <= kCutHitPixels && d < bestDist) {
            best = k;
            bestDist = d;
        }
    }
    return best;
}

bool SignalChart::nearPlayhead(double x) const
{
    return std::abs(xOfFrame(mPlayhead) - x) <= 5.0;
}

int SignalChart::dragTarget(double x, bool noSnap) const
{
    // Relative to where the cut was grabbed: no jump on press, and returning to the
    // press position returns the cut exactly to where it started.
    int frame = int(std::lround(mDragStartFrame + frameAtX(x) - frameAtX(mPressPos.x())));
    if (mSnapping && !noSnap) {
        const double tol = kSnapPixels * mRange.span() / std::max(1.0, plotRect().width());
        frame = mSnapper.snap(frame, tol);
    }
    const int index = mDocument->indexOfCut(mDragFrame);
    // Every clip keeps the editing rules' minimum length: the cut stops short of its neighbours.
    return mDocument->clampMoveTarget(index, frame);
}

int SignalChart::rejectedNear(double x) const
{
    if (!mDocument || !mShowRejected)
        return -1;
    int best = -1;
    double bestDist = kCutHitPixels + 1;
    for (int f : mDocument->rejectedFrames()) {
        const double d = std::abs(xOfFrame(f) - x);
        if (d <= kCutHitPixels && d < bestDist) {
            best = f;
            bestDist = d;
        }
    }
    return best;
}

QString SignalChart::cutToolTip(int cutIndex) const
{
    const Cut &c = mDocument->cut(cutIndex);
    const double t = c.frame * mDocument->frameTime();
    if (c.isConfirmed() && c.evidence.detector.isEmpty())
        return tr("Your cut: a new clip starts here\nframe %1, %2 s").arg(c.frame).arg(t, 0, 'f', 2);
    // First line in plain words; the detector's own numbers on the second.
    QString why;
    const Candidate &e = c.evidence;
    if (e.kind != Candidate::Kind::Score) {
        why = e.kind == Candidate::Kind::Maximum ? tr("the movement turns (a peak of the bone angles)")
                                                 : tr("the movement turns (a low point of the bone angles)");
    } else if (e.detector == QLatin1String(ChangePointDetector::kId) && e.ratio > 0) {
        why = tr("the motion changes (%1\u00d7 the threshold)").arg(e.ratio, 0, 'f', 1);
    } else if (e.ratio > 0) {
        why = tr("the motion changes (%1\u00d7 the required change)").arg(e.ratio, 0, 'f', 1);
    } else {
        why = tr("the motion changes");
    }
    const QString numbers = tr("frame %1, %2 s; %3")
                                .arg(c.frame)
                                .arg(t, 0, 'f', 2)
                                .arg(describeCandidate(e, mDocument->frameTime()));
    if (c.isConfirmed())
        return tr("Confirmed cut, proposed because %1\n%2").arg(why, numbers);
    return tr("Proposed here: %1\n%2").arg(why, numbers);
}

void SignalChart::showCutToolTip(int cutIndex, const QPoint &globalPos)
{
    // Kept while the mouse rests on the cut: the rectangle is the cut's hit area.
    const QPointF scenePoint(xOfFrame(mDocument->cut(cutIndex).frame), plotRect().top());
    const QPoint centre = mapFromScene(scenePoint);
    const QRect area(centre.x() - int(kCutHitPixels), 0, 2 * int(kCutHitPixels) + 1, viewport()->height());
    QToolTip::showText(globalPos, cutToolTip(cutIndex), viewport(), area, kCutToolTipMs);
}

// --- mouse ----------------------------------------------------------------------

void SignalChart::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (!mDocument || mDocument->frameCount() == 0 || event->button() != Qt::LeftButton) {
        event->accept();
        return;
    }
    const QPointF pos = event->position();
    const QRectF plot = plotRect();
    mPressPos = pos;
    const int cut = cutNear(pos.x());
    if (cut >= 0 && pos.y() >= plot.top() - 4 && pos.y() <= plot.bottom()) {
        mGesture = Gesture::DragCut;
        mDragFrame = mDragStartFrame = mDocument->cut(cut).frame;
        mDragId = mDocument->newDragId();
        selectCut(mDragFrame);
        QToolTip::hideText();
    } else if (nearPlayhead(pos.x()) || (pos.y() < plot.top() + kLabelStripHeight && pos.y() >= plot.top() - 6)) {
        mGesture = Gesture::Scrub;
        seek(frameAtClamped(pos.x()));
    } else if (event->modifiers() & Qt::ShiftModifier) {
        // Shift+drag on the background selects a range (Shift on a cut only turns snapping off).
        mGesture = Gesture::PressRange;
        mRangeAnchor = frameAtClamped(pos.x());
    } else {
        mGesture = Gesture::PressBackground;
        mPanStartFirst = mRange.first();
    }
    event->accept();
}

void SignalChart::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    switch (mGesture) {
    case Gesture::DragCut: {
        if (!mDocument)
            return;
        const int target = dragTarget(pos.x(), event->modifiers() & Qt::ShiftModifier);
        if (target != mDragFrame) {
            const EditResult r = mDocument->moveCut(mDragFrame, target, mDragId);
            if (r.ok()) {
                mDragFrame = target;
                seek(target);
            }
            if (!r.message().isEmpty())
                emit statusMessage(r.message());
        }
        return;
    }
    case Gesture::Scrub:
        seek(frameAtClamped(pos.x()));
        return;
    case Gesture::PressRange:
        if ((pos - mPressPos).manhattanLength() < kPanThreshold)
            return;
        mGesture = Gesture::SelectRange;
        [[fallthrough]];
    case Gesture::SelectRange: {
        const int frame = frameAtClamped(pos.x());
        setRange(std::min(mRangeAnchor, frame), std::max(mRangeAnchor, frame));
        return;
    }
    case Gesture::PressBackground:
        if ((pos - mPressPos).manhattanLength() < kPanThreshold)
            return;
        mGesture = Gesture::Pan;
        viewport()->setCursor(Qt::ClosedHandCursor);
        [[fallthrough]];
    case Gesture::Pan: {
        const double framesPerPixel = mRange.span() / std::max(1.0, plotRect().width());
        mRange.setRange(mPanStartFirst - (pos.x() - mPressPos.x()) * framesPerPixel,
                        mPanStartFirst - (pos.x() - mPressPos.x()) * framesPerPixel + mRange.span());
        updateSeries();
        return;
    }
    case Gesture::None:
        break;
    }
    // Hover feedback.
    int hover = -1;
    if (mDocument && plotRect().adjusted(0, -4, 0, 0).contains(pos)) {
        const int cut = cutNear(pos.x());
        if (cut >= 0) {
            hover = mDocument->cut(cut).frame;
            if (hover != mHoverCut || !QToolTip::isVisible())
                showCutToolTip(cut, event->globalPosition().toPoint());
        }
    }
    // The bracket of a clip's loop range says what it is.
    const QRectF loopStrip = LoopBrackets::strip(plotRect(), kLabelStripHeight);
    const int loopClip = hover < 0 && mDocument && loopStrip.adjusted(0, -2, 0, 2).contains(pos)
        ? LoopBrackets::clipAt(mDocument->cutList(), frameMapping(), pos.x())
        : -1;
    if (loopClip >= 0)
        QToolTip::showText(event->globalPosition().toPoint(), LoopBrackets::toolTip(mDocument->cutList(), loopClip, mDocument->frameTime()),
                           viewport(), loopStrip.toAlignedRect(), kCutToolTipMs);
    else if (hover < 0 && mHoverCut >= 0)
        QToolTip::hideText();
    if (hover != mHoverCut) {
        updateColumns(mHoverCut, mHoverCut);
        mHoverCut = hover;
        updateColumns(hover, hover);
    }
    if (hover >= 0)
        viewport()->setCursor(Qt::SizeHorCursor);
    else if (nearPlayhead(pos.x()) || (pos.y() < plotRect().top() + kLabelStripHeight && pos.y() >= plotRect().top()))
        viewport()->setCursor(Qt::PointingHandCursor);
    else
        viewport()->setCursor(Qt::ArrowCursor);
}

void SignalChart::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        event->accept();
        return;
    }
    if ((mGesture == Gesture::PressBackground || mGesture == Gesture::PressRange) && mDocument) {
        // A click: select the clip under the cursor (dropping the range) and put the playhead there.
        const int frame = frameAtClamped(event->position().x());
        selectCut(-1);
        clearSelectedRange();
        const int clip = mDocument->clipAt(frame);
        setSelectedClip(clip);
        emit clipSelected(clip);
        seek(frame);
    } else if (mGesture == Gesture::SelectRange && mDocument) {
        if (mRangeLast > mRangeFirst) {
            // The range replaces the selected clip as what "find similar" searches for.
            if (mSelectedClip >= 0) {
                setSelectedClip(-1);
                emit clipSelected(-1);
            }
            emit statusMessage(tr("Selected frames %1\u2013%2 (%3 s)")
                                   .arg(mRangeFirst)
                                   .arg(mRangeLast)
                                   .arg((mRangeLast - mRangeFirst + 1) * mDocument->frameTime(), 0, 'f', 2));
            emit rangeSelected(mRangeFirst, mRangeLast);
        } else {
            clearSelectedRange();
        }
    }
    finishGesture();
    event->accept();
}

void SignalChart::finishGesture()
{
    if (mGesture == Gesture::DragCut && mDocument)
        mDocument->finishDrag(mDragId);
    mGesture = Gesture::None;
    mDragId = -1;
    viewport()->setCursor(Qt::ArrowCursor);
    requestRepaint();
}

void SignalChart::cancelGesture()
{
    if (mGesture == Gesture::DragCut && mDocument) {
        mDocument->cancelDrag(mDragId);
        mSelectedCut = mDragStartFrame;
        seek(mDragStartFrame);
    } else if (mGesture == Gesture::Pan) {
        mRange.setRange(mPanStartFirst, mPanStartFirst + mRange.span());
        updateSeries();
    } else if (mGesture == Gesture::SelectRange) {
        clearSelectedRange();
    }
    mGesture = Gesture::None;
    mDragId = -1;
    viewport()->setCursor(Qt::ArrowCursor);
    requestRepaint();
}

void SignalChart::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (!mDocument || event->button() != Qt::LeftButton || !plotRect().contains(event->position())) {
        event->accept();
        return;
    }
    mGesture = Gesture::None;
    if (cutNear(event->position().x()) >= 0) {
        event->accept();
        return;
    }
    insertCutAt(frameAtClamped(event->position().x()));
    event->accept();
}

void SignalChart::wheelEvent(QWheelEvent *event)
{
    if (!mDocument || mDocument->frameCount() == 0)
        return;
    const QPoint delta = event->angleDelta();
    if (delta.y() != 0 && !(event->modifiers() & Qt::ShiftModifier)) {
        const double factor = std::pow(1.2, delta.y() / 120.0);
        mRange.zoom(factor, frameAtX(event->position().x()));
    } else {
        const int d = delta.y() != 0 ? delta.y() : delta.x();
        mRange.pan(-d / 120.0 * mRange.span() * 0.1);
    }
    updateSeries();
    event->accept();
}

void SignalChart::leaveEvent(QEvent *event)
{
    if (mHoverCut >= 0) {
        updateColumns(mHoverCut, mHoverCut);
        mHoverCut = -1;
    }
    QChartView::leaveEvent(event);
}

bool SignalChart::viewportEvent(QEvent *event)
{
    if (event->type() == QEvent::ToolTip && mDocument && mGesture == Gesture::None) {
        auto *help = static_cast<QHelpEvent *>(event);
        const int cut = plotRect().adjusted(0, -4, 0, 0).contains(help->pos()) ? cutNear(help->pos().x()) : -1;
        if (cut >= 0) {
            showCutToolTip(cut, help->globalPos());
            return true;
        }
    }
    return QChartView::viewportEvent(event);
}

// --- keyboard -------------------------------------------------------------------

bool SignalChart::event(QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride) {
        // Keys the chart handles itself win over window shortcuts while it has focus.
        auto *ke = static_cast<QKeyEvent *>(event);
        const int key = ke->key();
        const bool ctrl = ke->modifiers() & Qt::ControlModifier;
        if (key == Qt::Key_Delete || key == Qt::Key_Backspace || key == Qt::Key_Insert
            || key == Qt::Key_Return || key == Qt::Key_Enter || key == Qt::Key_Escape
            || (ctrl && (key == Qt::Key_Left || key == Qt::Key_Right))
            || (!ctrl && (key == Qt::Key_I || key == Qt::Key_F || key == Qt::Key_Plus
                          || key == Qt::Key_Minus || key == Qt::Key_Equal))) {
            event->accept();
            return true;
        }
    }
    return QChartView::event(event);
}

void SignalChart::keyPressEvent(QKeyEvent *event)
{
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    switch (event->key()) {
    case Qt::Key_Escape:
        if (mGesture != Gesture::None)
            cancelGesture();
        else if (hasSelectedRange())
            clearSelectedRange();
        else if (mSelectedCut >= 0)
            selectCut(-1);
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        removeSelectedCut();
        return;
    case Qt::Key_Insert:
    case Qt::Key_I:
        insertCutAtPlayhead();
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        confirmSelectedCut();
        return;
    case Qt::Key_F:
        fitAll();
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        mRange.zoom(1.5, mPlayhead);
        updateSeries();
        return;
    case Qt::Key_Minus:
        mRange.zoom(1 / 1.5, mPlayhead);
        updateSeries();
        return;
    case Qt::Key_Left:
        if (ctrl) {
            jumpToPreviousCut();
            return;
        }
        break;
    case Qt::Key_Right:
        if (ctrl) {
            jumpToNextCut();
            return;
        }
        break;
    default:
        break;
    }
    QChartView::keyPressEvent(event);
}

std::pair<int, int> SignalChart::queryRangeAt(double x) const
{
    // Inside the selected range: the range; elsewhere the clip under the cursor.
    const int frame = frameAtClamped(x);
    if (hasSelectedRange() && frame >= mRangeFirst && frame <= mRangeLast)
        return {mRangeFirst, mRangeLast};
    const int clip = mDocument->clipAt(frame);
    if (clip < 0)
        return {-1, -1};
    const Clip c = mDocument->clip(clip);
    return {c.first, c.last};
}

void SignalChart::contextMenuEvent(QContextMenuEvent *event)
{
    QMenu menu(this);
    if (mDocument && mDocument->frameCount() > 0) {
        const double x = event->pos().x();
        const int cut = cutNear(x);
        if (cut >= 0) {
            const int frame = mDocument->cut(cut).frame;
            selectCut(frame);
            menu.addAction(tr("&Delete Cut"), this, [this, frame] {
                report(mDocument->removeCut(frame));
            })->setShortcut(QKeySequence::Delete);
            if (!mDocument->cut(cut).isConfirmed())
                menu.addAction(tr("&Confirm Cut"), this, [this, frame] { mDocument->confirmCuts({frame}); })
                    ->setShortcut(Qt::Key_Return);
            else
                menu.addAction(tr("Make &Candidate"), this,
                               [this, frame] { mDocument->confirmCuts({frame}, CutState::Candidate); });
        } else if (const int rejected = rejectedNear(x); rejected >= 0) {
            menu.addAction(tr("&Restore Proposed Cut at Frame %1").arg(rejected), this,
                           [this, rejected] { report(mDocument->restoreCandidate(rejected)); });
        } else {
            const int frame = frameAtClamped(x);
            menu.addAction(tr("&Insert Cut Here"), this, [this, frame] { insertCutAt(frame); });
        }
        const auto [first, last] = queryRangeAt(x);
        if (first >= 0)
            menu.addAction(tr("Find &Similar Motions (Frames %1\u2013%2)").arg(first).arg(last), this,
                           [this, first = first, last = last] { emit findSimilarRequested(first, last); });
        menu.addSeparator();
    }
    menu.addAction(mFitAction);
    menu.addAction(mRawAction);
    menu.addAction(mBonesAction);
    menu.addAction(mSnapAction);
    menu.addAction(mShowRejectedAction);
    menu.exec(event->globalPos());
}

} // namespace mocapcut
