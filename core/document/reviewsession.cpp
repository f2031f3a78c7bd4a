// SPDX-License-Identifier: GPL-3.0-or-later
#include "reviewsession.h"

#include "document/motiondocument.h"

#include "analysis/detector.h"

#include <QCoreApplication>
#include <algorithm>

namespace mocapcut {

ReviewSession::ReviewSession(MotionDocument *doc)
    : mDoc(doc), mItems(queueOf(*doc)), mOutcomes(mItems.size(), ReviewOutcome::Open), mUndoIndex(doc->undoStack()->index())
{
    goToPending(0);
}

std::vector<ReviewItem> ReviewSession::queueOf(const MotionDocument &doc)
{
    std::vector<ReviewItem> items;
    for (const Cut &c : doc.cutList().cuts()) {
        if (c.isConfirmed())
            continue;
        ReviewItem item;
        item.kind = ReviewItem::Kind::Cut;
        item.frame = c.frame;
        item.confidence = candidateConfidence(c.evidence);
        items.push_back(item);
    }
    for (int i = 0; i < doc.clipCount(); ++i) {
        // One item per clip that shows a suggestion (a long suggestion may be shown by two).
        const SuggestedLabel *s = doc.clip(i).label.isEmpty() ? doc.suggestionFor(i) : nullptr;
        if (!s)
            continue;
        ReviewItem item;
        item.kind = ReviewItem::Kind::Label;
        item.frame = doc.cutList().clipFirst(i);
        item.suggestion = *s;
        item.confidence = s->confidence;
        items.push_back(item);
    }
    std::stable_sort(items.begin(), items.end(), [](const ReviewItem &a, const ReviewItem &b) {
        return a.confidence != b.confidence ? a.confidence < b.confidence : a.frame < b.frame;
    });
    return items;
}

int ReviewSession::countOf(ReviewOutcome outcome) const
{
    return int(std::count(mOutcomes.begin(), mOutcomes.end(), outcome));
}

int ReviewSession::clipOfLabel(int index) const
{
    const ReviewItem &it = item(index);
    if (it.kind != ReviewItem::Kind::Label)
        return -1;
    const auto shows = [&](int c) {
        if (c < 0 || !mDoc->clip(c).label.isEmpty())
            return false;
        const SuggestedLabel *s = mDoc->suggestionFor(c);
        return s && *s == it.suggestion;
    };
    // The clip that began at the item's frame, wherever its cuts are now; else another clip
    // showing the suggestion (cut edits may have split or merged it).
    if (const int own = mDoc->clipAt(it.frame); shows(own))
        return own;
    const int first = mDoc->clipAt(std::max(0, it.suggestion.first));
    const int last = mDoc->clipAt(std::min(mDoc->frameCount() - 1, it.suggestion.last));
    for (int c = first; c >= 0 && c <= last; ++c)
        if (shows(c))
            return c;
    return -1;
}

bool ReviewSession::isPending(int index) const
{
    const ReviewItem &it = item(index);
    if (it.kind == ReviewItem::Kind::Label)
        return clipOfLabel(index) >= 0;
    const int cut = mDoc->indexOfCut(it.frame);
    return cut >= 0 && !mDoc->cut(cut).isConfirmed();
}

std::pair<int, int> ReviewSession::framesOf(int index) const
{
    const ReviewItem &it = item(index);
    if (it.kind == ReviewItem::Kind::Cut)
        return {it.frame, it.frame};
    const int clip = clipOfLabel(index);
    if (clip < 0)
        return {-1, -1};
    const Clip c = mDoc->clip(clip);
    return {c.first, c.last};
}

EditResult ReviewSession::accept()
{
    if (isFinished())
        return EditResult::refused(QCoreApplication::translate("ReviewSession", "The review is finished."));
    const int index = mCurrent;
    const ReviewItem &it = item(index);
    EditResult result;
    if (isPending(index)) {
        result = decide(index, ReviewOutcome::Accepted, [&] {
            return it.kind == ReviewItem::Kind::Cut ? mDoc->confirmCuts({it.frame}) : mDoc->acceptSuggestion(clipOfLabel(index));
        });
        if (!result.ok())
            return result;
    }
    // A cut the user already settled (nudged into place) is kept as it is.
    goToPending(index + 1);
    return result;
}

EditResult ReviewSession::reject()
{
    if (isFinished())
        return EditResult::refused(QCoreApplication::translate("ReviewSession", "The review is finished."));
    const int index = mCurrent;
    const ReviewItem &it = item(index);
    EditResult result;
    // A nudged cut is confirmed but still this item's: rejecting it deletes it.
    const bool hasCut = it.kind == ReviewItem::Kind::Cut && mDoc->indexOfCut(it.frame) >= 0;
    if (hasCut || isPending(index)) {
        result = decide(index, ReviewOutcome::Rejected, [&] {
            return it.kind == ReviewItem::Kind::Cut ? mDoc->removeCut(it.frame) : mDoc->dismissSuggestion(clipOfLabel(index));
        });
        if (!result.ok())
            return result;
    }
    goToPending(index + 1);
    return result;
}

EditResult ReviewSession::nudge(int delta)
{
    if (isFinished())
        return EditResult::refused(QCoreApplication::translate("ReviewSession", "The review is finished."));
    const int index = mCurrent;
    ReviewItem &it = mItems[size_t(index)];
    if (it.kind != ReviewItem::Kind::Cut)
        return EditResult::refused(QCoreApplication::translate("ReviewSession", "Only a cut can be nudged; this is a label."));
    if (mDoc->indexOfCut(it.frame) < 0)
        return EditResult::refused(QCoreApplication::translate("ReviewSession", "This cut is no longer there."));
    const int from = it.frame;
    const ReviewOutcome before = outcome(index);
    if (mNudge.item != index) {
        finishNudge();
        mNudge.gesture = mDoc->newDragId();
        mNudge.item = index;
    }
    const int entriesBefore = mDoc->undoStack()->index();
    mPushing = true;
    // A nudge towards a neighbour stops at the minimum clip, as a drag does; a cut already there
    // is refused with the document's reason.
    const int target = mDoc->clampMoveTarget(mDoc->indexOfCut(from), from + delta);
    const EditResult result = mDoc->moveCut(from, target != from ? target : from + delta, mNudge.gesture);
    mPushing = false;
    if (!result.ok())
        return result;
    it.frame = target;
    const int entries = mDoc->undoStack()->index();
    // Nudges of one item in a row are one gesture, so they merge into one undo entry. A new
    // entry (the first nudge, or the stack refused to merge) starts the gesture's record.
    if (entries > entriesBefore) {
        mNudge.frameBefore = from;
        mNudge.outcomeBefore = before;
    } else if (entries < entriesBefore) {
        // Nudged back to where the gesture began: the stack dropped the entry, as for a drag.
        mOutcomes[size_t(index)] = mNudge.outcomeBefore;
        mSteps.erase(std::remove_if(mSteps.begin(), mSteps.end(), [entries](const Step &s) { return s.undoIndex > entries; }),
                     mSteps.end());
        mUndoIndex = entries;
        mNudge = {};
        return result;
    }
    mOutcomes[size_t(index)] = ReviewOutcome::Moved;
    record(index, mNudge.frameBefore, mNudge.outcomeBefore);
    return result;
}

void ReviewSession::finishNudge()
{
    if (mNudge.gesture >= 0)
        mDoc->finishDrag(mNudge.gesture);
    mNudge = {};
}

void ReviewSession::next()
{
    if (!isFinished())
        goToPending(mCurrent + 1);
}

void ReviewSession::previous()
{
    for (int i = std::min(mCurrent, count()) - 1; i >= 0; --i) {
        if (isPending(i) || outcome(i) == ReviewOutcome::Moved) {
            finishNudge();
            mCurrent = i;
            return;
        }
    }
}

void ReviewSession::restart()
{
    goToPending(0);
}

void ReviewSession::goToPending(int from)
{
    finishNudge();
    mCurrent = from;
    while (mCurrent < count() && !isPending(mCurrent))
        ++mCurrent;
}

EditResult ReviewSession::decide(int itemIndex, ReviewOutcome decided, const std::function<EditResult()> &request)
{
    const ReviewOutcome before = outcome(itemIndex);
    mPushing = true;
    const EditResult result = request();
    mPushing = false;
    if (result.ok()) {
        mOutcomes[size_t(itemIndex)] = decided;
        record(itemIndex, item(itemIndex).frame, before);
    }
    return result;
}

void ReviewSession::record(int itemIndex, int frameBefore, ReviewOutcome before)
{
    const QUndoStack *stack = mDoc->undoStack();
    mUndoIndex = stack->index();
    // Steps on entries the new one replaced (undone, then a new edit) are gone.
    mSteps.erase(std::remove_if(mSteps.begin(), mSteps.end(), [this](const Step &s) { return s.undoIndex >= mUndoIndex; }),
                 mSteps.end());
    Step step;
    step.command = stack->command(mUndoIndex - 1);
    step.undoIndex = mUndoIndex;
    step.item = itemIndex;
    step.frameBefore = frameBefore;
    step.frameAfter = item(itemIndex).frame;
    step.outcomeBefore = before;
    step.outcomeAfter = outcome(itemIndex);
    mSteps.push_back(step);
}

bool ReviewSession::stepApplied(const Step &step, int undoIndex) const
{
    return step.undoIndex <= undoIndex;
}

void ReviewSession::syncToUndoIndex(int index)
{
    if (mPushing || index == mUndoIndex)
        return;
    // Any other move of the stack (an undo, another edit) ends a run of nudges.
    finishNudge();
    const QUndoStack *stack = mDoc->undoStack();
    // Entries of the session that another edit has replaced no longer exist.
    mSteps.erase(std::remove_if(mSteps.begin(), mSteps.end(),
                                [stack](const Step &s) { return s.undoIndex > stack->count() || stack->command(s.undoIndex - 1) != s.command; }),
                 mSteps.end());
    int touched = -1;
    if (index < mUndoIndex) {
        for (auto s = mSteps.rbegin(); s != mSteps.rend(); ++s) {
            if (s->undoIndex > index && s->undoIndex <= mUndoIndex) {
                mItems[size_t(s->item)].frame = s->frameBefore;
                mOutcomes[size_t(s->item)] = s->outcomeBefore;
                touched = s->item;
            }
        }
    } else {
        for (const Step &s : mSteps) {
            if (s.undoIndex > mUndoIndex && stepApplied(s, index)) {
                mItems[size_t(s.item)].frame = s.frameAfter;
                mOutcomes[size_t(s.item)] = s.outcomeAfter;
                touched = s.item;
            }
        }
    }
    mUndoIndex = index;
    if (touched >= 0)
        mCurrent = touched;
}

} // namespace mocapcut
