// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers for the detector / evaluation tests: load a real take's features, make
// synthetic bone-angle signals with a known change.

#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "io/takereader.h"
#include "model/featuresignal.h"

#include <QString>
#include <cmath>
#include <functional>
#include <random>

namespace mocapcut::testing {

/** Reads a take and computes its features with the auto-detected bone map. */
inline bool loadFeatures(const QString &path, FeatureSignal &out, QString *error)
{
    Take take;
    LoadError loadError;
    if (!readTake(path, take, loadError)) {
        *error = loadError.toString();
        return false;
    }
    const BoneMapResult map = detectBoneMap(take.skeleton);
    if (!map.ok()) {
        *error = map.message;
        return false;
    }
    return computeFeatures(take, map.map, out, error);
}

/**
 * A FeatureSignal of `seconds` at `fps` whose 8 angles are angle(t, bone) (radians)
 * plus optional Gaussian noise (real capture is never noise-free); Q is their norm.
 */
inline FeatureSignal syntheticSignal(double seconds, double fps, const std::function<double(double, int)> &angle,
                                     double noiseRadians = 0.0)
{
    std::mt19937 rng(12345); // fixed seed: the same signal every run
    std::normal_distribution<double> noise(0.0, noiseRadians > 0 ? noiseRadians : 1.0);
    FeatureSignal s;
    s.frameCount = static_cast<int>(std::lround(seconds * fps));
    s.frameTime = 1.0 / fps;
    s.angles.resize(static_cast<size_t>(s.frameCount) * kLimbBoneCount);
    s.q.resize(static_cast<size_t>(s.frameCount));
    for (int i = 0; i < s.frameCount; ++i) {
        double q2 = 0;
        for (int k = 0; k < kLimbBoneCount; ++k) {
            const double a = angle(i / fps, k) + (noiseRadians > 0 ? noise(rng) : 0.0);
            s.angles[static_cast<size_t>(i) * kLimbBoneCount + static_cast<size_t>(k)] = static_cast<float>(a);
            q2 += a * a;
        }
        s.q[static_cast<size_t>(i)] = static_cast<float>(std::sqrt(q2));
    }
    return s;
}

/**
 * Two exercises: arms swinging at 1 Hz (legs still) until `changeAt` seconds, then
 * legs swinging at 0.7 Hz (arms still), like jumping jacks followed by knee raises.
 */
inline double armsThenLegs(double t, int bone, double changeAt)
{
    const bool arm = bone < 4;
    const double rest = arm ? 1.6 : 2.9;
    if (t < changeAt)
        return arm ? rest + 0.8 * std::sin(2 * M_PI * 1.0 * t + 0.3 * bone) : rest;
    return arm ? rest : rest - 0.5 - 0.5 * std::sin(2 * M_PI * 0.7 * t + M_PI * (bone % 2));
}

} // namespace mocapcut::testing
