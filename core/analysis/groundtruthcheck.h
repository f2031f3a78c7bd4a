// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "evaluation.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * Whether the cut windows of a ground truth agree with its cuts: every window names a cut
 * of `cuts`, contains it (first <= cut <= last) and is the only window of that cut. A window
 * that misses its cut would let matchCuts() accept detections around some other frame.
 * Returns an empty string or a translated reason naming the cut.
 */
QString cutWindowProblem(const GroundTruth &truth);

/**
 * Whether segments are frame ranges in order that do not overlap (start <= end, each one
 * after the previous). Returns an empty string or a translated reason naming the segment.
 */
QString segmentOrderProblem(const std::vector<GroundTruth::Segment> &segments);

} // namespace mocapcut
