// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

namespace mocapcut {

class CutList;

/**
 * A label the project's curated takes suggest for the frames [first, last] of a take, with
 * its confidence (0..1). A suggestion is not a label: it is shown beside the clip it covers
 * until the user accepts it (then it becomes the clip's label, an undoable edit) or types
 * another. It is kept by frame range, not by clip, so moving, adding or removing cuts
 * never loses it: a clip shows the suggestion that covers most of its frames.
 */
struct SuggestedLabel {
    int first = 0;
    int last = 0;
    QString label;           ///< never empty (unknown clips get no suggestion)
    double confidence = 0.0;

    bool operator==(const SuggestedLabel &o) const
    {
        return first == o.first && last == o.last && label == o.label && confidence == o.confidence;
    }
    bool operator!=(const SuggestedLabel &o) const { return !(*this == o); }
};

/** Sorted by first frame, not overlapping. */
using SuggestedLabels = std::vector<SuggestedLabel>;

/**
 * The suggestion covering most of the frames [first, last], when it covers more than half
 * of them; nullptr otherwise. O(log n).
 */
const SuggestedLabel *dominantSuggestion(const SuggestedLabels &suggestions, int first, int last);

/**
 * A label suggestion the user dismissed, for the clip of frames [first, last]: renewed
 * proposals do not suggest that label for that clip again. It holds while a clip without a
 * label has exactly these frames; a renewal that moves the candidate cuts around it carries
 * it to the clip holding most of its frames (carryDismissals()). Labelling the clip, or
 * moving, adding or removing a cut around it, ends it (the next renewal drops it).
 */
struct DismissedSuggestion {
    int first = 0;
    int last = 0;
    QString label;

    bool operator==(const DismissedSuggestion &o) const { return first == o.first && last == o.last && label == o.label; }
    bool operator!=(const DismissedSuggestion &o) const { return !(*this == o); }
    bool operator<(const DismissedSuggestion &o) const
    {
        return first != o.first ? first < o.first : last != o.last ? last < o.last : label < o.label;
    }
};

/** Sorted (operator<), unique. Several labels may be dismissed for one clip. */
using DismissedSuggestions = std::vector<DismissedSuggestion>;

/** Adds d to dismissed, keeping it sorted and unique. */
void addDismissal(DismissedSuggestions &dismissed, const DismissedSuggestion &d);

/** Whether d holds on cuts: a clip without a label has exactly its frames. */
bool dismissalHolds(const DismissedSuggestion &d, const CutList &cuts);

/**
 * The dismissals that hold on `before`, each moved to the clip of `after` that holds most of
 * its frames (dropped when that clip has a label): what a renewal of the proposals that turns
 * the cut list before into after keeps. Sorted, unique.
 */
DismissedSuggestions carryDismissals(const DismissedSuggestions &dismissed, const CutList &before, const CutList &after);

/**
 * suggestions without the dismissed ones: for each dismissal that holds on cuts whose clip
 * the suggestion shown for it has the dismissed label, that suggestion loses the clip's frames
 * (what it covers outside the clip stays). Stays sorted and not overlapping.
 */
SuggestedLabels withoutDismissed(SuggestedLabels suggestions, const DismissedSuggestions &dismissed, const CutList &cuts);

} // namespace mocapcut
