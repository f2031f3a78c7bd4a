// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/featuresignal.h"

#include <memory>

namespace mocapcut {

/**
 * The chart output of a take whose method is "library": Q low-passed at cutoffHz, and as
 * candidates the evidence of the cut list's proposed (not confirmed) cuts, so a changed
 * low-pass or bone map keeps the library's proposals.
 */
std::shared_ptr<const DetectionOutput> libraryOutputOf(const FeatureSignal &features, double cutoffHz, const CutList &cuts);

} // namespace mocapcut
