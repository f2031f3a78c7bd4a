// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cutlist.h"
#include "suggestedlabel.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * What a detector proposed for a take before the user edited it: the detector, the cuts it
 * put on the take as candidates and the labels it suggested for its clips (by frame range,
 * with their confidence), and the take's frame time then (the tolerances of the edit count
 * are in seconds). Saved with the take; cut and label edits never change it, a new
 * detection run replaces it (see MotionDocument::proposal()). Once the take is curated,
 * the curated cuts and labels are scored against it (analysis/proposaledits.h).
 */
struct ProposalRecord {
    QString method;             ///< detector id ("changepoint", "library", ...); empty = no record
    double frameTime = 0.0;     ///< seconds per frame of the take when it was proposed
    std::vector<int> cuts;      ///< proposed cut frames, ascending
    SuggestedLabels labels;     ///< the proposed clips that carried a label (sorted, not overlapping)
    /**
     * The labels were learned only from other performers' takes (no curated take of the take's
     * performer, LibraryProposal::labelledFromOtherPerformersOnly()): they need checking.
     */
    bool labelsFromOtherPerformers = false;

    bool isSet() const { return !method.isEmpty(); }
    bool operator==(const ProposalRecord &o) const
    {
        return method == o.method && frameTime == o.frameTime && cuts == o.cuts && labels == o.labels
            && labelsFromOtherPerformers == o.labelsFromOtherPerformers;
    }
    bool operator!=(const ProposalRecord &o) const { return !(*this == o); }

    /** The record of a detection that left `cuts` on the take: its candidates (not the confirmed cuts) are the proposal. */
    static ProposalRecord ofCandidates(const QString &method, const CutList &cuts, SuggestedLabels labels, double frameTime);
};

} // namespace mocapcut
