// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

namespace mocapcut {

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

} // namespace mocapcut
