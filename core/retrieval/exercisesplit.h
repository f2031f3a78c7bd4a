// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "labelevidence.h"

#include <vector>

namespace mocapcut {

/**
 * Step 5 of the library detector (docs/EVALUATION.md): each clip between edges (samples,
 * 0 = e0 < e1 < ... < m) is cut at the split candidates (samples, sorted) at least minClip
 * samples from its ends into pieces; each piece takes its cheapest label (summed
 * LabelEvidence::cost(), as steps 5b and 6) and equal neighbours join; where that label changes
 * the clip is cut, provided every part keeps its label by keepsLabel(). Returns the new edges.
 */
std::vector<int> splitWhereTwoExercises(const std::vector<int> &edges, const std::vector<int> &splitSamples,
                                        const LabelEvidence &evidence, int minClip);

} // namespace mocapcut
