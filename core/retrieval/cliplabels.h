// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "labelevidence.h"

#include <Eigen/Core>

#include <vector>

namespace mocapcut {

/**
 * Step 6 of the library detector (docs/EVALUATION.md): a label per clip between edges (samples;
 * the states: the L labels, then unknown = L) by a Viterbi over the clips. A clip costs its
 * summed LabelEvidence::cost() for a label (each sample's distance, at most the threshold),
 * unknown costs the threshold per sample; neighbours never share a known label (the change
 * points say the motion changed there). segCost gets each clip's costs, a column per clip:
 * whether a clip keeps its label is decided afterwards, by keepsLabel() on them.
 */
std::vector<int> viterbiLabels(const std::vector<int> &edges, const LabelEvidence &evidence, Eigen::MatrixXd &segCost);

} // namespace mocapcut
