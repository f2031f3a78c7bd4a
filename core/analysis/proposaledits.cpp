// SPDX-License-Identifier: GPL-3.0-or-later
#include "proposaledits.h"

#include "evaluation.h"

#include <algorithm>

namespace mocapcut {

ProposalEdits &ProposalEdits::operator+=(const ProposalEdits &o)
{
    proposedCuts += o.proposedCuts;
    curatedCuts += o.curatedCuts;
    matched += o.matched;
    moved += o.moved;
    deleted += o.deleted;
    inserted += o.inserted;
    labelsProposed += o.labelsProposed;
    labelsAccepted += o.labelsAccepted;
    return *this;
}

namespace {

/** Index of the curated clip (between curatedCuts) holding most of the frames [first, last]; the earliest on a tie. */
int dominantClip(const std::vector<int> &curatedCuts, int first, int last)
{
    // Clip i is [i == 0 ? 0 : cuts[i-1], i == n ? end : cuts[i] - 1].
    const auto clipOf = [&](int frame) {
        return static_cast<size_t>(std::upper_bound(curatedCuts.begin(), curatedCuts.end(), frame) - curatedCuts.begin());
    };
    size_t best = clipOf(first);
    int bestFrames = -1;
    for (size_t clip = clipOf(first); clip <= clipOf(last); ++clip) {
        const int clipFirst = clip == 0 ? 0 : curatedCuts[clip - 1];
        const int clipLast = clip == curatedCuts.size() ? last : curatedCuts[clip] - 1;
        const int frames = std::min(last, clipLast) - std::max(first, clipFirst) + 1;
        if (frames > bestFrames) {
            best = clip;
            bestFrames = frames;
        }
    }
    return static_cast<int>(best);
}

} // namespace

ProposalEdits countProposalEdits(const ProposalRecord &proposal, const std::vector<int> &curatedCuts,
                                 const QStringList &curatedLabels, int frameCount)
{
    GroundTruth truth;
    truth.fps = proposal.frameTime > 0 ? 1.0 / proposal.frameTime : 0.0;
    truth.frames = frameCount;
    truth.cuts = curatedCuts;
    const MatchResult match = matchCuts(truth, proposal.cuts, kProposalToleranceSeconds);
    const EditCount edits = match.editsFromCandidates(kDefaultDragToleranceSeconds);
    ProposalEdits out;
    out.proposedCuts = match.counts.detected;
    out.curatedCuts = match.counts.truth;
    out.matched = match.counts.matched;
    out.moved = edits.drags;
    out.deleted = edits.deletes;
    out.inserted = edits.inserts;
    for (const SuggestedLabel &g : proposal.labels) {
        const int first = std::max(0, g.first);
        const int last = frameCount > 0 ? std::min(g.last, frameCount - 1) : g.last;
        if (g.label.trimmed().isEmpty() || last < first)
            continue;
        ++out.labelsProposed;
        const int clip = dominantClip(curatedCuts, first, last);
        if (clip < curatedLabels.size() && curatedLabels[clip].trimmed() == g.label.trimmed())
            ++out.labelsAccepted;
    }
    return out;
}

} // namespace mocapcut
