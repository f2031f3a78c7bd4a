// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "evaluation.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * How well a detector setting chosen on annotated takes does on a take it was not chosen
 * on. Scoring a detector on the same takes its defaults were picked on flatters it; with a
 * handful of annotated takes the honest estimate is leave-one-take-out cross-validation:
 * for each take, pick the setting that scores best on all the *other* takes and score that
 * setting on the held-out take; pool the held-out counts.
 */

/** One setting of a detector (a sensitivity, or a set of internal settings) and its counts per take. */
struct SettingScores {
    QString label;                   ///< e.g. "param 0.50" (shown to the user as is)
    std::vector<MatchCounts> perTake; ///< one entry per take, the same take order for every setting
};

/** One fold: the take held out, the setting chosen without it, and how that setting does on it. */
struct HeldOutFold {
    size_t take = 0;         ///< index into perTake
    size_t chosen = 0;       ///< index of the chosen setting
    MatchCounts training;    ///< the chosen setting pooled over the other takes
    MatchCounts heldOut;     ///< the chosen setting on the held-out take
    int tiedSettings = 0;    ///< how many settings had the chosen one's training F1
    /** Held-out matched / detected averaged over the tied settings (the expected counts of a random pick among them). */
    double tiedMatched = 0.0;
    double tiedDetected = 0.0;
};

struct CrossValidation {
    std::vector<HeldOutFold> folds; ///< one per take, in take order
    MatchCounts heldOut;            ///< the first-listed choices, pooled over the folds (sum the counts, then divide)
    /** Pooled over the folds with every fold's ties averaged: the estimate that cannot favour a setting listed first. */
    double tiedMatched = 0.0;
    double tiedDetected = 0.0;
    int truth = 0;
    double tiedPrecision() const { return tiedDetected > 0 ? tiedMatched / tiedDetected : 0.0; }
    double tiedRecall() const { return truth > 0 ? tiedMatched / truth : 0.0; }
    double tiedF1() const { return tiedDetected + truth > 0 ? 2.0 * tiedMatched / (tiedDetected + truth) : 0.0; }
};

/**
 * Leave-one-take-out over these settings. The choice maximises the pooled F1 of the other
 * takes; among equal F1 the setting listed first is "chosen" (callers list the shipped
 * default first, then by distance from it). That tie-break is not neutral when the default
 * was itself picked on all the takes, held-out one included, so each fold also averages the
 * held-out counts over all tied settings (tiedMatched/tiedDetected): the estimate to quote.
 * Needs at least two takes; with fewer, or no settings, the result is empty.
 */
CrossValidation leaveOneTakeOut(const std::vector<SettingScores> &settings);

/**
 * The sensitivity grid of a cross-validation: 0.05 .. 0.95 in steps of 0.05, ordered by
 * distance from the default (nearest first, the lower of two equally near first).
 */
std::vector<double> sensitivityGrid(double defaultParam);

} // namespace mocapcut
