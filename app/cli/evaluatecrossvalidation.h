// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/evaluation.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"

#include <QString>
#include <vector>

namespace mocapcut {
class Detector;
}

namespace mocapcut::cli {

/** One annotated take, read and analysed once for all the settings a cross-validation tries. */
struct AnnotatedTake {
    GroundTruth truth;
    FeatureSignal features;
};

struct CrossValidationRequest {
    std::vector<const Detector *> detectors;
    DetectionParams params;     ///< param = the default the sensitivity grid is ordered around
    double toleranceSeconds = 0.5;
    bool settingsGrid = false;  ///< changepoint: also its internal settings, not only the sensitivity
    bool json = false;
};

/**
 * mocapcut-cli evaluate --cross-validate: leave-one-take-out over the sensitivity grid of
 * each detector (and with --settings-grid over the change-point detector's internal
 * settings), printed as a table or JSON. Returns an ExitCode.
 */
int runCrossValidation(const std::vector<AnnotatedTake> &takes, const CrossValidationRequest &request);

} // namespace mocapcut::cli
