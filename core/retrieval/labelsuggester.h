// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "similaritysearch.h"

#include <QString>

#include <atomic>
#include <functional>
#include <vector>

namespace mocapcut {

/** A proposed label for an unlabelled clip, with the labelled clip it resembles most. */
struct LabelSuggestion {
    int take = -1;
    int clip = -1;
    QString label;
    float distance = 0.0f;  ///< DTW distance to the nearest labelled stretch
    int sourceTake = -1;
    int sourceClip = -1;
    int sourceFirst = 0;    ///< the matching stretch inside the source clip
    int sourceLast = -1;
};

/** Tuning of LabelSuggester. */
struct SuggestOptions {
    float maxDistance = 5.0f;      ///< no suggestion when even the nearest labelled stretch is farther (correct CMU neighbours: 1.7-3.1, the unknown Jog 7-8)
    double queryMaxSeconds = 3.0;  ///< the centre of a long clip is enough to recognise it
    SearchOptions search;          ///< window lengths, band, ... (topK and clipFilter are set by the suggester)
};

/**
 * "Suggest labels": nearest-neighbour classification of the unlabelled clips by DTW.
 * For each unlabelled clip the centre (at most queryMaxSeconds) is searched inside
 * the labelled clips of the library; the label of the nearest one is proposed when its
 * distance is within maxDistance. Suggestions are only shown; LabelMatches applies
 * the ones the user accepts.
 */
class LabelSuggester {
public:
    using Progress = std::function<void(int done, int total)>;

    explicit LabelSuggester(const SimilarityLibrary &library) : mLibrary(library) {}

    /** Suggestions sorted by distance (best first). Stops early when *cancel becomes true. */
    std::vector<LabelSuggestion> suggest(const SuggestOptions &options = {}, const std::atomic<bool> *cancel = nullptr,
                                         const Progress &progress = {}) const;

private:
    const SimilarityLibrary &mLibrary;
};

} // namespace mocapcut
