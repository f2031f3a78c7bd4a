// SPDX-License-Identifier: GPL-3.0-or-later
#include "suggestedlabel.h"

#include "cutlist.h"

#include <algorithm>

namespace mocapcut {

const SuggestedLabel *dominantSuggestion(const SuggestedLabels &suggestions, int first, int last)
{
    if (last < first || suggestions.empty())
        return nullptr;
    // The first suggestion that ends at or after `first`; the ones after it start later.
    auto it = std::lower_bound(suggestions.begin(), suggestions.end(), first,
                               [](const SuggestedLabel &s, int frame) { return s.last < frame; });
    const SuggestedLabel *best = nullptr;
    int bestOverlap = 0;
    for (; it != suggestions.end() && it->first <= last; ++it) {
        const int overlap = std::min(last, it->last) - std::max(first, it->first) + 1;
        if (overlap > bestOverlap) {
            bestOverlap = overlap;
            best = &*it;
        }
    }
    return 2 * bestOverlap > last - first + 1 ? best : nullptr;
}

void addDismissal(DismissedSuggestions &dismissed, const DismissedSuggestion &d)
{
    const auto it = std::lower_bound(dismissed.begin(), dismissed.end(), d);
    if (it == dismissed.end() || *it != d)
        dismissed.insert(it, d);
}

namespace {

/** The clip of cuts with exactly the frames [first, last], or -1. */
int clipWithFrames(const CutList &cuts, int first, int last)
{
    if (first < 0 || last < first || last >= cuts.frameCount())
        return -1;
    const int c = cuts.clipAt(first);
    return c >= 0 && cuts.clipFirst(c) == first && cuts.clipLast(c) == last ? c : -1;
}

} // namespace

bool dismissalHolds(const DismissedSuggestion &d, const CutList &cuts)
{
    const int c = clipWithFrames(cuts, d.first, d.last);
    return c >= 0 && cuts.clipAttributes(c).label.isEmpty();
}

DismissedSuggestions carryDismissals(const DismissedSuggestions &dismissed, const CutList &before, const CutList &after)
{
    DismissedSuggestions out;
    if (after.frameCount() < 1)
        return out;
    for (const DismissedSuggestion &d : dismissed) {
        if (!dismissalHolds(d, before) || d.first > after.frameCount() - 1)
            continue;
        // The clip of `after` holding most of the frames [d.first, d.last] (the first on a tie).
        const int lastFrame = std::min(d.last, after.frameCount() - 1);
        int best = -1;
        int bestOverlap = 0;
        for (int c = after.clipAt(d.first); c >= 0 && c < after.clipCount() && after.clipFirst(c) <= lastFrame; ++c) {
            const int overlap = std::min(lastFrame, after.clipLast(c)) - std::max(d.first, after.clipFirst(c)) + 1;
            if (overlap > bestOverlap) {
                bestOverlap = overlap;
                best = c;
            }
        }
        if (best < 0 || !after.clipAttributes(best).label.isEmpty())
            continue;
        addDismissal(out, {after.clipFirst(best), after.clipLast(best), d.label});
    }
    return out;
}

SuggestedLabels withoutDismissed(SuggestedLabels suggestions, const DismissedSuggestions &dismissed, const CutList &cuts)
{
    for (const DismissedSuggestion &d : dismissed) {
        if (!dismissalHolds(d, cuts))
            continue;
        const SuggestedLabel *shown = dominantSuggestion(suggestions, d.first, d.last);
        if (!shown || shown->label != d.label)
            continue;
        auto it = suggestions.begin() + (shown - suggestions.data());
        const SuggestedLabel s = *it;
        it = suggestions.erase(it);
        // What the suggestion covers outside the clip stays, in order.
        SuggestedLabels parts;
        if (s.first < d.first)
            parts.push_back({s.first, d.first - 1, s.label, s.confidence});
        if (s.last > d.last)
            parts.push_back({d.last + 1, s.last, s.label, s.confidence});
        suggestions.insert(it, parts.begin(), parts.end());
    }
    return suggestions;
}

} // namespace mocapcut
