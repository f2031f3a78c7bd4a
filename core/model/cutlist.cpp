// SPDX-License-Identifier: GPL-3.0-or-later
#include "cutlist.h"

#include <QCoreApplication>
#include <algorithm>
#include <cassert>

namespace mocapcut {

namespace {
bool frameLess(const Cut &c, int frame) { return c.frame < frame; }
}

CutList::CutList(int frameCount)
    : mFrameCount(std::max(0, frameCount))
{
    if (mFrameCount > 0)
        mClips.resize(1);
}

int CutList::setFrameCount(int frameCount)
{
    frameCount = std::max(0, frameCount);
    int dropped = 0;
    while (!mCuts.empty() && mCuts.back().frame > frameCount - 1) {
        remove(cutCount() - 1);
        ++dropped;
    }
    mFrameCount = frameCount;
    // A loop running past the shorter take's end no longer fits its (last) clip.
    if (!mClips.empty() && mClips.back().loop.isSet() && mClips.back().loop.last > frameCount - 1)
        mClips.back().loop = LoopRange();
    mRejected.erase(std::remove_if(mRejected.begin(), mRejected.end(), [&](int f) { return f > frameCount - 1; }),
                    mRejected.end());
    if (mFrameCount == 0) {
        dropped += cutCount();
        mCuts.clear();
        mClips.clear();
    } else if (mClips.empty()) {
        mClips.resize(1);
    }
    return dropped;
}

std::vector<int> CutList::cutFrames() const
{
    std::vector<int> frames;
    frames.reserve(mCuts.size());
    for (const Cut &c : mCuts)
        frames.push_back(c.frame);
    return frames;
}

int CutList::lowerBound(int frame) const
{
    return static_cast<int>(std::lower_bound(mCuts.begin(), mCuts.end(), frame, frameLess) - mCuts.begin());
}

int CutList::indexOf(int frame) const
{
    const int i = lowerBound(frame);
    return i < cutCount() && cut(i).frame == frame ? i : -1;
}

int CutList::clipAt(int frame) const
{
    if (frame < 0 || frame >= mFrameCount)
        return -1;
    // The clip index is the number of cuts at or before frame.
    return static_cast<int>(std::upper_bound(mCuts.begin(), mCuts.end(), frame,
                                             [](int f, const Cut &c) { return f < c.frame; })
                            - mCuts.begin());
}

int CutList::clipFirst(int clipIndex) const
{
    return clipIndex <= 0 ? 0 : cut(clipIndex - 1).frame;
}

int CutList::clipLast(int clipIndex) const
{
    return clipIndex >= cutCount() ? mFrameCount - 1 : cut(clipIndex).frame - 1;
}

Clip CutList::clip(int clipIndex) const
{
    Clip c;
    c.index = clipIndex;
    c.first = clipFirst(clipIndex);
    c.last = clipLast(clipIndex);
    const ClipAttributes &a = clipAttributes(clipIndex);
    c.label = a.label;
    c.excluded = a.excluded;
    c.loop = a.loop;
    return c;
}

std::vector<Clip> CutList::clips() const
{
    std::vector<Clip> out;
    out.reserve(mClips.size());
    for (int i = 0; i < clipCount(); ++i)
        out.push_back(clip(i));
    return out;
}

QString CutList::canInsert(int frame) const
{
    if (mFrameCount < 2)
        return QCoreApplication::translate("CutList", "The take is too short to cut.");
    if (frame < 1 || frame > mFrameCount - 1)
        return QCoreApplication::translate("CutList", "Frame %1 is outside the take (cuts go from frame 1 to %2).")
            .arg(frame).arg(mFrameCount - 1);
    if (hasCut(frame))
        return QCoreApplication::translate("CutList", "There is already a cut at frame %1.").arg(frame);
    return {};
}

QString CutList::canRemove(int frame) const
{
    if (!hasCut(frame))
        return QCoreApplication::translate("CutList", "There is no cut at frame %1.").arg(frame);
    return {};
}

QString CutList::canMove(int fromFrame, int toFrame, int minClipFrames) const
{
    const int index = indexOf(fromFrame);
    if (index < 0)
        return QCoreApplication::translate("CutList", "There is no cut at frame %1.").arg(fromFrame);
    if (toFrame < 1 || toFrame > mFrameCount - 1)
        return QCoreApplication::translate("CutList", "Frame %1 is outside the take (cuts go from frame 1 to %2).")
            .arg(toFrame).arg(mFrameCount - 1);
    if (toFrame != fromFrame && hasCut(toFrame))
        return QCoreApplication::translate("CutList", "There is already a cut at frame %1.").arg(toFrame);
    if (index > 0 && toFrame < cut(index - 1).frame)
        return QCoreApplication::translate("CutList", "A cut cannot pass the cut at frame %1.").arg(cut(index - 1).frame);
    if (index + 1 < cutCount() && toFrame > cut(index + 1).frame)
        return QCoreApplication::translate("CutList", "A cut cannot pass the cut at frame %1.").arg(cut(index + 1).frame);
    const int nearest = clampMoveTarget(index, toFrame, minClipFrames);
    const int shortest = std::max(1, minClipFrames); // a plain variable: lupdate reads no call as the count
    if (nearest == toFrame)
        return {};
    if (nearest == fromFrame) // already that close (or closer): it cannot move this way at all
        return QCoreApplication::translate("CutList", "A clip keeps at least %n frame(s) (the detection's minimum clip): the cut at frame %1 cannot move that way.",
                                           nullptr, shortest)
            .arg(fromFrame);
    return QCoreApplication::translate("CutList", "A clip keeps at least %n frame(s) (the detection's minimum clip): the cut can go as far as frame %1.",
                                       nullptr, shortest)
        .arg(nearest);
}

QString CutList::checkClipIndex(int clipIndex) const
{
    if (clipIndex < 0 || clipIndex >= clipCount())
        return QCoreApplication::translate("CutList", "There is no clip %1 (the take has %n clip(s)).", nullptr, clipCount())
            .arg(clipIndex + 1);
    return {};
}

int CutList::clampMoveTarget(int index, int frame, int minClipFrames) const
{
    if (index < 0 || index >= cutCount())
        return frame;
    // Clip index runs from the previous cut (or frame 0) up to this cut, clip index + 1 from this
    // cut up to the next one (or the take's end): both keep at least gap frames, or as many as
    // they have now when that is fewer.
    const int gap = std::max(1, minClipFrames);
    const int current = cut(index).frame;
    const int previous = index > 0 ? cut(index - 1).frame : 0;
    const int next = index + 1 < cutCount() ? cut(index + 1).frame : mFrameCount;
    const int lo = std::min(std::max(1, previous + gap), current);
    const int hi = std::max(std::min(mFrameCount - 1, next - gap), current);
    return std::clamp(frame, lo, hi);
}

int CutList::insert(const Cut &cut)
{
    const int index = lowerBound(cut.frame);
    const size_t at = static_cast<size_t>(index); // the position in both vectors
    assert(at >= mCuts.size() || mCuts[at].frame != cut.frame);
    mCuts.insert(mCuts.begin() + index, cut);
    // Clip `index` is split; the new right half (index + 1) copies its attributes, except the
    // loop: it stays with the half that holds its frames, and neither keeps a loop the cut
    // falls inside (its seam would be in the other clip).
    const ClipAttributes attrs = mClips[at];
    mClips.insert(mClips.begin() + index + 1, attrs);
    ClipAttributes &left = mClips[at];
    ClipAttributes &right = mClips[at + 1];
    if (!left.loop.fitsIn(clipFirst(index), clipLast(index)))
        left.loop = LoopRange();
    if (!right.loop.fitsIn(clipFirst(index + 1), clipLast(index + 1)))
        right.loop = LoopRange();
    return index;
}

CutList::Removed CutList::remove(int index)
{
    const size_t at = static_cast<size_t>(index); // the position in both vectors
    Removed r;
    r.cut = mCuts[at];
    r.left = mClips[at];
    r.right = mClips[at + 1];
    ClipAttributes merged = r.left;
    if (merged.label.isEmpty())
        merged.label = r.right.label;
    merged.excluded = r.left.excluded && r.right.excluded;
    if (!merged.loop.isSet())
        merged.loop = r.right.loop;  // it lies inside the merged clip too
    mCuts.erase(mCuts.begin() + index);
    mClips.erase(mClips.begin() + index + 1);
    mClips[at] = merged;
    return r;
}

int CutList::restore(const Removed &removed)
{
    const int index = insert(removed.cut);
    const size_t at = static_cast<size_t>(index);
    mClips[at] = removed.left;
    mClips[at + 1] = removed.right;
    return index;
}

void CutList::move(int index, int frame)
{
    mCuts[static_cast<size_t>(index)].frame = frame;
    for (int clip : {index, index + 1}) {
        LoopRange &loop = mClips[static_cast<size_t>(clip)].loop;
        if (loop.isSet() && !loop.fitsIn(clipFirst(clip), clipLast(clip)))
            loop = LoopRange();
    }
}

void CutList::setState(int index, CutState state)
{
    mCuts[static_cast<size_t>(index)].state = state;
}

void CutList::setEvidence(int index, const Candidate &evidence)
{
    mCuts[static_cast<size_t>(index)].evidence = evidence;
}

void CutList::setClipLabel(int clipIndex, const QString &label)
{
    mClips[static_cast<size_t>(clipIndex)].label = label;
}

void CutList::setClipExcluded(int clipIndex, bool excluded)
{
    mClips[static_cast<size_t>(clipIndex)].excluded = excluded;
}

void CutList::setClipLoop(int clipIndex, const LoopRange &loop)
{
    mClips[static_cast<size_t>(clipIndex)].loop = loop;
}

void CutList::setClipAttributes(int clipIndex, const ClipAttributes &attributes)
{
    mClips[static_cast<size_t>(clipIndex)] = attributes;
}

namespace {

/**
 * Which new clip inherits the attributes (label, export flag) of which old clip when a cut
 * list is replaced: each old clip gives them to one new clip, the one holding most of its
 * frames, and each new clip takes them from one old clip. Pairs are taken by the frames they
 * share, largest first (ties: the earlier new clip), so a label lands on the piece that holds
 * most of the labelled frames and a boundary that shifted keeps the labels on both sides.
 */
std::vector<std::pair<int, int>> attributeHeirs(const CutList &before, const CutList &after)
{
    struct Overlap {
        int frames, newClip, oldClip;
    };
    std::vector<Overlap> overlaps;
    // Both lists partition the same frames, so the overlapping pairs are found in one sweep.
    int n = 0;
    for (int o = 0; o < before.clipCount(); ++o) {
        const int first = before.clipFirst(o), last = before.clipLast(o);
        while (n < after.clipCount() && after.clipLast(n) < first)
            ++n;
        for (int k = n; k < after.clipCount() && after.clipFirst(k) <= last; ++k)
            overlaps.push_back({std::min(last, after.clipLast(k)) - std::max(first, after.clipFirst(k)) + 1, k, o});
    }
    std::stable_sort(overlaps.begin(), overlaps.end(), [](const Overlap &a, const Overlap &b) {
        return a.frames != b.frames ? a.frames > b.frames : a.newClip < b.newClip;
    });
    std::vector<char> oldUsed(before.allClipAttributes().size(), 0), newUsed(after.allClipAttributes().size(), 0);
    std::vector<std::pair<int, int>> heirs;
    for (const Overlap &p : overlaps) {
        if (oldUsed[static_cast<size_t>(p.oldClip)] || newUsed[static_cast<size_t>(p.newClip)])
            continue;
        oldUsed[static_cast<size_t>(p.oldClip)] = newUsed[static_cast<size_t>(p.newClip)] = 1;
        heirs.emplace_back(p.oldClip, p.newClip);
    }
    return heirs;
}

} // namespace

CutList CutList::withCandidates(const CandidateList &candidates, const CandidateFilter &filter) const
{
    std::vector<Cut> cuts;
    cuts.reserve(mCuts.size() + candidates.size());
    std::vector<int> confirmed;
    for (const Cut &c : mCuts)
        if (c.isConfirmed()) {
            cuts.push_back(c);
            confirmed.push_back(c.frame);
        }
    const int minGap = std::max(1, filter.minClipFrames);
    auto nearConfirmed = [&](int frame) {
        // The nearest confirmed cuts are the ones either side of frame.
        const auto it = std::lower_bound(confirmed.begin(), confirmed.end(), frame);
        if (it != confirmed.end() && *it - frame < minGap)
            return true;
        return it != confirmed.begin() && frame - *(it - 1) < minGap;
    };
    for (const Candidate &cand : candidates) {
        if (cand.frame < 1 || cand.frame > mFrameCount - 1 || nearConfirmed(cand.frame)
            || isNearRejected(cand.frame, filter.rejectToleranceFrames))
            continue;
        Cut c;
        c.frame = cand.frame;
        c.state = CutState::Candidate;
        c.evidence = cand;
        cuts.push_back(c);
    }
    std::stable_sort(cuts.begin(), cuts.end(), [](const Cut &a, const Cut &b) { return a.frame < b.frame; });
    cuts.erase(std::unique(cuts.begin(), cuts.end(), [](const Cut &a, const Cut &b) { return a.frame == b.frame; }),
               cuts.end());

    CutList out(mFrameCount);
    out.mCuts = std::move(cuts);
    out.mRejected = mRejected;
    out.mClips.assign(static_cast<size_t>(out.clipCount()), ClipAttributes());
    for (const auto &[oldClip, newClip] : attributeHeirs(*this, out)) {
        ClipAttributes inherited = clipAttributes(oldClip);
        inherited.loop = LoopRange();
        out.setClipAttributes(newClip, inherited);
    }
    // A loop goes with its frames: to the new clip that holds it whole, if one does.
    for (const ClipAttributes &a : mClips) {
        if (!a.loop.isSet())
            continue;
        const int i = out.clipAt(a.loop.first);
        if (i >= 0 && a.loop.last <= out.clipLast(i) && !out.clipAttributes(i).loop.isSet())
            out.setClipLoop(i, a.loop);
    }
    return out;
}

bool CutList::isNearRejected(int frame, int tolerance) const
{
    const auto it = std::lower_bound(mRejected.begin(), mRejected.end(), frame - std::max(0, tolerance));
    return it != mRejected.end() && *it <= frame + std::max(0, tolerance);
}

bool CutList::addRejected(int frame)
{
    const auto it = std::lower_bound(mRejected.begin(), mRejected.end(), frame);
    if (it != mRejected.end() && *it == frame)
        return false;
    mRejected.insert(it, frame);
    return true;
}

bool CutList::removeRejected(int frame)
{
    const auto it = std::lower_bound(mRejected.begin(), mRejected.end(), frame);
    if (it == mRejected.end() || *it != frame)
        return false;
    mRejected.erase(it);
    return true;
}

void CutList::setRejectedFrames(std::vector<int> frames)
{
    frames.erase(std::remove_if(frames.begin(), frames.end(),
                                [&](int f) { return f < 1 || f > mFrameCount - 1; }),
                 frames.end());
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    mRejected = std::move(frames);
}

CutList CutList::fromCuts(int frameCount, std::vector<Cut> cuts, std::vector<ClipAttributes> clips)
{
    CutList out(frameCount);
    std::stable_sort(cuts.begin(), cuts.end(), [](const Cut &a, const Cut &b) { return a.frame < b.frame; });
    cuts.erase(std::remove_if(cuts.begin(), cuts.end(),
                              [&](const Cut &c) { return c.frame < 1 || c.frame > frameCount - 1; }),
               cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end(), [](const Cut &a, const Cut &b) { return a.frame == b.frame; }),
               cuts.end());
    out.mCuts = std::move(cuts);
    if (static_cast<int>(clips.size()) == out.clipCount())
        out.mClips = std::move(clips);
    else
        out.mClips.assign(static_cast<size_t>(out.clipCount()), ClipAttributes());
    int clip = 0;
    for (ClipAttributes &a : out.mClips) {
        if (a.loop.isSet() && !a.loop.fitsIn(out.clipFirst(clip), out.clipLast(clip)))
            a.loop = LoopRange();
        ++clip;
    }
    return out;
}

bool CutList::isValid(QString *why) const
{
    auto fail = [&](const QString &reason) {
        if (why)
            *why = reason;
        return false;
    };
    if (static_cast<int>(mClips.size()) != clipCount())
        return fail(QStringLiteral("%1 clip attributes for %2 clips").arg(mClips.size()).arg(clipCount()));
    for (size_t i = 0; i < mCuts.size(); ++i) {
        const int f = mCuts[i].frame;
        if (f < 1 || f > mFrameCount - 1)
            return fail(QStringLiteral("cut %1 at frame %2 out of range").arg(i).arg(f));
        if (i > 0 && mCuts[i - 1].frame >= f)
            return fail(QStringLiteral("cut %1 at frame %2 not after frame %3").arg(i).arg(f).arg(mCuts[i - 1].frame));
    }
    for (int i = 0; i < clipCount(); ++i) {
        const LoopRange &loop = clipAttributes(i).loop;
        if (loop.isSet() && !loop.fitsIn(clipFirst(i), clipLast(i)))
            return fail(QStringLiteral("loop %1-%2 of clip %3 outside frames %4-%5")
                            .arg(loop.first).arg(loop.last).arg(i).arg(clipFirst(i)).arg(clipLast(i)));
    }
    return true;
}

} // namespace mocapcut
