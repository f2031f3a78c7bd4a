// SPDX-License-Identifier: GPL-3.0-or-later
#include "suggestedlabel.h"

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

} // namespace mocapcut
