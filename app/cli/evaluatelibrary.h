// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/evaluation.h"
#include "model/featuresignal.h"

#include <memory>
#include <vector>

namespace mocapcut::cli {

/** One annotated take for the library's leave-one-take-out: truth (with segments), features, bone directions. */
struct LibraryFoldTake {
    GroundTruth truth;
    std::shared_ptr<const FeatureSignal> features;
    std::shared_ptr<const std::vector<float>> directions;
    std::vector<float> boneLengths; ///< restBoneLengths()
};

/**
 * mocapcut-cli evaluate --method library --cross-validate: each take held out in turn, its
 * library the other annotated takes (their true cuts and segment labels, as if curated);
 * cut P/R/F1, edits from the proposals vs by hand, frame label accuracy on frames whose label
 * the library knows, and the share of frames of exercises it does not know left unlabelled;
 * the change-point detector alongside. Returns an ExitCode.
 */
int runLibraryCrossValidation(const std::vector<LibraryFoldTake> &takes, double dragToleranceSeconds, bool json);

} // namespace mocapcut::cli
