// SPDX-License-Identifier: GPL-3.0-or-later
#include "crossvalidation.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

CrossValidation leaveOneTakeOut(const std::vector<SettingScores> &settings)
{
    CrossValidation cv;
    if (settings.empty())
        return cv;
    const size_t takes = settings.front().perTake.size();
    if (takes < 2)
        return cv;
    for (size_t held = 0; held < takes; ++held) {
        HeldOutFold fold;
        fold.take = held;
        const auto heldOutOf = [held](const SettingScores &s) { return held < s.perTake.size() ? s.perTake[held] : MatchCounts{}; };
        std::vector<double> trainingF1(settings.size());
        double bestF1 = -1.0;
        for (size_t s = 0; s < settings.size(); ++s) {
            MatchCounts training;
            for (size_t t = 0; t < takes && t < settings[s].perTake.size(); ++t)
                if (t != held)
                    training += settings[s].perTake[t];
            // 2m / (detected + true) in one correctly rounded division: equal fractions give the
            // same double, so ties are found (2pr / (p + r) can differ in the last bit).
            const int denominator = training.detected + training.truth;
            trainingF1[s] = denominator > 0 ? 2.0 * training.matched / denominator : 0.0;
            if (trainingF1[s] > bestF1) {
                bestF1 = trainingF1[s];
                fold.chosen = s;
                fold.training = training;
            }
        }
        // Exact comparison is right here (see above).
        for (size_t s = 0; s < settings.size(); ++s)
            if (trainingF1[s] == bestF1) {
                const MatchCounts h = heldOutOf(settings[s]);
                ++fold.tiedSettings;
                fold.tiedMatched += h.matched;
                fold.tiedDetected += h.detected;
            }
        fold.tiedMatched /= fold.tiedSettings;
        fold.tiedDetected /= fold.tiedSettings;
        fold.heldOut = heldOutOf(settings[fold.chosen]);
        cv.heldOut += fold.heldOut;
        cv.tiedMatched += fold.tiedMatched;
        cv.tiedDetected += fold.tiedDetected;
        cv.truth += fold.heldOut.truth;
        cv.folds.push_back(fold);
    }
    return cv;
}

std::vector<double> sensitivityGrid(double defaultParam)
{
    std::vector<double> grid;
    for (int i = 1; i <= 19; ++i)
        grid.push_back(i * 0.05);
    std::stable_sort(grid.begin(), grid.end(), [defaultParam](double a, double b) {
        // Rounded to 1e-9 so that 0.45 and 0.55 count as equally near 0.5 (then the lower first).
        const double da = std::round(std::abs(a - defaultParam) * 1e9), db = std::round(std::abs(b - defaultParam) * 1e9);
        return da < db;
    });
    return grid;
}

} // namespace mocapcut
