// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/editresult.h"
#include "model/suggestedlabel.h"

#include <QString>
#include <functional>
#include <vector>

namespace mocapcut {

class MotionDocument;

/** One proposal of a take waiting for the user's decision in a review. */
struct ReviewItem {
    enum class Kind { Cut, Label };
    Kind kind = Kind::Cut;
    /** Cut: where the proposed cut is now (a nudge moves it). Label: the first frame of its clip when the review began. */
    int frame = 0;
    SuggestedLabel suggestion;   ///< Label only: the suggestion (kept by frame range, so it survives cut edits)
    double confidence = 0.0;     ///< 0..1 (candidateConfidence(), SuggestedLabel::confidence)
};

/** What happened to one item of a review. */
enum class ReviewOutcome { Open, Accepted, Rejected, Moved };

/**
 * A review of one take's proposals: its candidate cuts and the label suggestions of its
 * unlabelled clips, least confident first. The session steps through them and turns each
 * key into one request of the document, so every decision is one undo entry:
 *
 *  - accept(): a cut is confirmed (MotionDocument::confirmCuts()), a label accepted
 *    (acceptSuggestion()); then on to the next item;
 *  - reject(): a cut is deleted (removeCut(), which remembers the rejected frame), a
 *    suggestion dismissed (dismissSuggestion()); then on to the next item;
 *  - nudge(delta): the cut moves by delta frames (moveCut(); it is confirmed there), stopping
 *    the minimum clip short of a neighbour as a drag does; nudges of one item in a row are
 *    one undo entry, like a drag;
 *  - next() / previous(): goes on without deciding.
 *
 * So a take whose proposals are right costs one accept() per proposal. Items the user settled
 * another way meanwhile (a cut deleted on the chart, a label typed) are passed over. After an
 * undo or redo of its own steps, syncToUndoIndex() moves the session back to the item the undo
 * touched (and a nudged cut's item back to the frame it had then), so stepping on from there
 * works on the document as it now is.
 */
class ReviewSession {
public:
    /** The queue of doc as it is now (may be empty: nothing to review). */
    explicit ReviewSession(MotionDocument *doc);

    /** The proposals of doc in review order: least confident first (ties: earlier frame first). */
    static std::vector<ReviewItem> queueOf(const MotionDocument &doc);

    MotionDocument *document() const { return mDoc; }
    int count() const { return int(mItems.size()); }
    /** Index of the current item; count() once the review went past the last one (finished). */
    int current() const { return mCurrent; }
    bool isFinished() const { return mCurrent >= count(); }
    const ReviewItem &item(int index) const { return mItems[size_t(index)]; }
    ReviewOutcome outcome(int index) const { return mOutcomes[size_t(index)]; }
    int countOf(ReviewOutcome outcome) const;

    /** Whether item index still waits for a decision in the document. */
    bool isPending(int index) const;
    /** Label items: the unlabelled clip that shows the item's suggestion now, or -1. */
    int clipOfLabel(int index) const;
    /**
     * The frames the item is about: a cut's frame (twice), a label's clip range. (-1, -1) when
     * it is settled and its clip gone.
     */
    std::pair<int, int> framesOf(int index) const;

    EditResult accept();
    EditResult reject();
    /**
     * Moves the current cut by delta frames, or as far as the minimum clip from a neighbour
     * allows (MotionDocument::clampMoveTarget()); refused for a label, or when the cut cannot move
     * that way at all.
     */
    EditResult nudge(int delta);
    /** Goes on to the next pending item (finished after the last). */
    void next();
    /** Goes back to the previous item that is pending (stays when there is none). */
    void previous();
    /** Starts at the first pending item (a new session starts there already). */
    void restart();

    /** Call when the document's undo stack moved to index (undo, redo, or a new entry). */
    void syncToUndoIndex(int index);

private:
    /** A decision pushed by the session: the undo index after it, its item, a cut's frame before and after. */
    struct Step {
        const void *command = nullptr; ///< the undo entry (an index alone would not notice a new entry replacing an undone one)
        int undoIndex = 0;
        int item = 0;
        int frameBefore = 0;
        int frameAfter = 0;
        ReviewOutcome outcomeBefore = ReviewOutcome::Open;
        ReviewOutcome outcomeAfter = ReviewOutcome::Open;
    };
    /**
     * Runs request (the document edit of an accept or a reject) as the session's own push and,
     * when the document takes it, gives the item its decided outcome and records the step.
     */
    EditResult decide(int item, ReviewOutcome decided, const std::function<EditResult()> &request);
    void record(int item, int frameBefore, ReviewOutcome before);
    bool stepApplied(const Step &step, int undoIndex) const;
    void goToPending(int from);
    /** Ends the current run of nudges: the next nudge starts a new undo entry. */
    void finishNudge();

    MotionDocument *mDoc;
    std::vector<ReviewItem> mItems;
    std::vector<ReviewOutcome> mOutcomes;
    std::vector<Step> mSteps;
    int mCurrent = 0;
    int mUndoIndex = 0;
    bool mPushing = false;  ///< a request of the session is on its way onto the stack
    /** The run of nudges on one item that merges into one undo entry (a drag gesture of the document). */
    struct NudgeRun {
        int gesture = -1;
        int item = -1;
        int frameBefore = 0;                           ///< the cut's frame before the run
        ReviewOutcome outcomeBefore = ReviewOutcome::Open; ///< the item's outcome before the run
    };
    NudgeRun mNudge;
};

} // namespace mocapcut
