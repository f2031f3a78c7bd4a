// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "clip.h"
#include "cut.h"

#include <QString>
#include <vector>

namespace mocapcut {

/** What a detection may propose next to the user's decisions (see CutList::withCandidates()). */
struct CandidateFilter {
    /** No candidate closer than this to a confirmed cut (the detector's minimum clip length). */
    int minClipFrames = 0;
    /** No candidate within this distance of a rejected frame. */
    int rejectToleranceFrames = 0;
};

/**
 * The cuts of one take and the attributes of the clips between them.
 *
 * Invariants (checked by isValid()): cuts are sorted, unique and in
 * 1 ... frameCount-1; there is exactly one ClipAttributes per clip, i.e.
 * cutCount()+1 of them (0 clips when frameCount is 0); a clip's loop range, when
 * set, lies inside the clip (every mutator that changes clip ranges keeps it so,
 * except setClipLoop(), whose caller validates). Clip i is
 * [i == 0 ? 0 : cut(i-1).frame, i == cutCount() ? frameCount-1 : cut(i).frame - 1].
 *
 * Lookups are O(log n) binary searches. Inserting or removing one cut is a
 * single vector insert/erase (memmove), so thousands of cuts stay cheap;
 * bulk replacement (detection) is O(n log n), never quadratic.
 *
 * This is a plain value with no signals and no undo; MotionDocument wraps it.
 * Mutators do not validate beyond asserts: callers (commands) validate first
 * with the can...() functions, which return a translated reason or an empty string.
 */
class CutList {
public:
    CutList() = default;
    explicit CutList(int frameCount);

    int frameCount() const { return mFrameCount; }
    /** Changes the frame count; cuts outside 1 ... frameCount-1 are dropped (their clips merge). Returns how many were dropped. */
    int setFrameCount(int frameCount);

    int cutCount() const { return static_cast<int>(mCuts.size()); }
    const Cut &cut(int index) const { return mCuts[static_cast<size_t>(index)]; }
    const std::vector<Cut> &cuts() const { return mCuts; }
    /** Frames of all cuts, ascending. */
    std::vector<int> cutFrames() const;
    /** Index of the cut at exactly this frame, or -1. */
    int indexOf(int frame) const;
    /** Index the cut would get if inserted at frame (first cut with frame >= frame). */
    int lowerBound(int frame) const;
    bool hasCut(int frame) const { return indexOf(frame) >= 0; }

    int clipCount() const { return mFrameCount > 0 ? cutCount() + 1 : 0; }
    /** Index of the clip containing frame, or -1 if frame is outside the take. */
    int clipAt(int frame) const;
    int clipFirst(int clipIndex) const;
    int clipLast(int clipIndex) const;
    const ClipAttributes &clipAttributes(int clipIndex) const { return mClips[static_cast<size_t>(clipIndex)]; }
    const std::vector<ClipAttributes> &allClipAttributes() const { return mClips; }
    Clip clip(int clipIndex) const;
    std::vector<Clip> clips() const;

    /** Reasons an edit is invalid (translated), empty when it is fine. */
    QString canInsert(int frame) const;
    QString canRemove(int frame) const;
    /**
     * Moving keeps the cut between its neighbours, so its index never changes, and leaves the
     * clips on both sides at least minClipFrames long (see clampMoveTarget()).
     */
    QString canMove(int fromFrame, int toFrame, int minClipFrames) const;
    QString checkClipIndex(int clipIndex) const;
    /**
     * Nearest frame to frame that cut index may move to: the clips on either side (from frame 0
     * and to the take's end for the first and last cut) keep at least minClipFrames (at least 1)
     * frames. A cut already closer than that to a neighbour may stay where it is and move away,
     * but not come closer. frame itself when index is not a cut.
     */
    int clampMoveTarget(int index, int frame, int minClipFrames) const;

    // --- mutators (no validation; commands validate first) -------------------
    /**
     * Inserts a cut and splits the clip it falls into; both halves keep its label and export
     * flag, its loop range stays with the half that holds it (neither keeps it when the cut is
     * inside it). Returns the cut index.
     */
    int insert(const Cut &cut);
    /**
     * Removes cut index and merges the clips on either side into the left one.
     * The merged clip keeps the left clip's attributes, or the right clip's label
     * and loop range when the left one had none; excluded only if both were. Returns what it
     * needs to undo: the removed cut and the attributes of both clips.
     */
    struct Removed {
        Cut cut;
        ClipAttributes left;
        ClipAttributes right;
    };
    Removed remove(int index);
    /** Undo of remove(): reinserts the cut and restores both clips' attributes. Returns the cut index. */
    int restore(const Removed &removed);
    /**
     * Moves cut index to frame (must stay between its neighbours). A loop range of the two
     * clips beside it that no longer lies inside its clip is cleared.
     */
    void move(int index, int frame);
    void setState(int index, CutState state);
    void setEvidence(int index, const Candidate &evidence);
    void setClipLabel(int clipIndex, const QString &label);
    void setClipExcluded(int clipIndex, bool excluded);
    void setClipLoop(int clipIndex, const LoopRange &loop);
    void setClipAttributes(int clipIndex, const ClipAttributes &attributes);

    /**
     * The cut list detection would give: the confirmed cuts of this list plus the
     * candidates, except those on or closer than filter.minClipFrames to a confirmed
     * cut and those within filter.rejectToleranceFrames of a rejected frame. Each old
     * clip gives its attributes (label, export flag) to one new clip, the one holding most
     * of its frames; each new clip takes them from one old clip (pairs by shared frames,
     * largest first); the other parts start unlabelled. A loop range goes to the new clip
     * that holds all its frames (none when a cut falls inside it). Rejected frames are kept.
     */
    CutList withCandidates(const CandidateList &candidates, const CandidateFilter &filter = CandidateFilter()) const;

    // --- rejected candidates: frames the user removed a proposed cut from --------
    /** Sorted, unique frames; detection proposes nothing near them again. */
    const std::vector<int> &rejectedFrames() const { return mRejected; }
    /** Whether a rejected frame lies within tolerance frames of frame. */
    bool isNearRejected(int frame, int tolerance) const;
    /** Adds frame (no-op when present); returns whether it was added. */
    bool addRejected(int frame);
    /** Removes frame; returns whether it was there. */
    bool removeRejected(int frame);
    /** Replaces the rejected frames (sorted, deduplicated, frames outside the take dropped). */
    void setRejectedFrames(std::vector<int> frames);

    /**
     * Builds a list from saved data. cuts may be in any order; clip attributes are
     * matched by position when their count is cutCount()+1, otherwise defaults. A loop
     * range outside its clip is dropped.
     */
    static CutList fromCuts(int frameCount, std::vector<Cut> cuts, std::vector<ClipAttributes> clips = {});

    /** Checks every invariant; on failure returns false and says why in *why. */
    bool isValid(QString *why = nullptr) const;

    bool operator==(const CutList &o) const
    {
        return mFrameCount == o.mFrameCount && mCuts == o.mCuts && mClips == o.mClips && mRejected == o.mRejected;
    }
    bool operator!=(const CutList &o) const { return !(*this == o); }

private:
    int mFrameCount = 0;
    std::vector<Cut> mCuts;
    std::vector<ClipAttributes> mClips;
    std::vector<int> mRejected;
};

} // namespace mocapcut
