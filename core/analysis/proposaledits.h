// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/proposalrecord.h"

#include <QStringList>
#include <vector>

namespace mocapcut {

/**
 * How far a take's proposal was from what the user made of it: the edit count of
 * docs/EVALUATION.md ("Edits to reach the ground truth") with the curated take as the ground
 * truth. The proposed cuts are matched one-to-one, nearest first, to the curated cuts within
 * kProposalToleranceSeconds (matchCuts(), as tests/tools/score_cuts.py); a matched cut more
 * than kDefaultDragToleranceSeconds from its curated cut was moved, an unmatched proposed cut
 * deleted, an unmatched curated cut inserted.
 *
 * A proposed label (a proposed clip that carried one) is accepted when the curated clip
 * holding most of that clip's frames (the earliest on a tie) has the same label (both trimmed,
 * case-sensitive); any other label, or none, is a changed label.
 */
struct ProposalEdits {
    int proposedCuts = 0;
    int curatedCuts = 0;
    int matched = 0;        ///< proposed cuts kept within the tolerance
    int moved = 0;          ///< of those, further than the drag tolerance from the curated cut
    int deleted = 0;        ///< proposed, matched nothing
    int inserted = 0;       ///< curated, nothing proposed near it
    int labelsProposed = 0;
    int labelsAccepted = 0;

    int edits() const { return deleted + inserted + moved; }
    /** Cutting by hand: every curated cut inserted. */
    int byHand() const { return curatedCuts; }
    ProposalEdits &operator+=(const ProposalEdits &o);
};

/** Tolerance within which a proposed cut counts as kept: the protocol's headline +-0.5 s. */
constexpr double kProposalToleranceSeconds = 0.5;

/**
 * The edits from `proposal` to a curated take of frameCount frames whose cuts are curatedCuts
 * (ascending) and whose clips (curatedCuts.size() + 1 of them, in order) are labelled
 * curatedLabels (empty = unlabelled). The proposal's frameTime converts the tolerances.
 */
ProposalEdits countProposalEdits(const ProposalRecord &proposal, const std::vector<int> &curatedCuts,
                                 const QStringList &curatedLabels, int frameCount);

} // namespace mocapcut
