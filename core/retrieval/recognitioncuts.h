// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "labelevidence.h"

#include <vector>

namespace mocapcut {

/** The clips' sample edges after recognition cuts (0 = e0 < e1 < ... < m) and which edges those cuts are. */
struct RecognitionCuts {
    std::vector<int> edges;
    std::vector<int> recognised; ///< sorted
};

/**
 * Step 5b of the library detector (docs/EVALUATION.md): where the label evidence inside one
 * clip changes from one exercise to another, the clip is cut at the sample whose two parts are
 * cheapest to explain by two different labels (summed LabelEvidence::cost()), each part at
 * least minClip samples, when both parts keep their labels by keepsLabel() on those costs and
 * at least one of the two labels is one the performer's own curated takes have (across
 * performers the recognition is too weak to cut on its own). The parts are split again the
 * same way. A change point between a recognition cut and the next edge whose two sides are the
 * same recognised exercise is dropped: the recognition cut has replaced it.
 */
RecognitionCuts cutWhereRecognitionChanges(const std::vector<int> &edges, const LabelEvidence &evidence, int minClip);

} // namespace mocapcut
