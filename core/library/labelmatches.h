// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <vector>

namespace mocapcut {

class Project;
struct SimilarityMatch;
struct LabelSuggestion;

/** What a labelling request did. */
struct LabelMatchesResult {
    int clipsLabelled = 0;  ///< clips whose label changed
    int takesChanged = 0;   ///< undo macros pushed (one per take)
    int skipped = 0;        ///< matches that did not land on a clip (too small a part of it) or already had the label
};

/**
 * "Label all matches as …" and accepting label suggestions: pushes one undo macro per
 * take (MacroGuard around SetClipLabelCommand via MotionDocument::setClipLabel), so
 * each take's Undo takes back all of its new labels at once and nothing else.
 * Clips are looked up again in the current document, so a stale search result never
 * labels the wrong clip.
 */
class LabelMatches {
public:
    /**
     * Labels the clip each match lands on: the clip containing its middle frame, when the
     * match is that clip or covers at least minCoverage of it (default 30 %: a 2-second match must not
     * label a whole unsegmented take).
     */
    static LabelMatchesResult apply(Project &project, const std::vector<SimilarityMatch> &matches,
                                    const QString &label, double minCoverage = 0.3);
    /** Applies accepted suggestions (each names its take, clip and label). */
    static LabelMatchesResult applySuggestions(Project &project, const std::vector<LabelSuggestion> &suggestions);
};

} // namespace mocapcut
