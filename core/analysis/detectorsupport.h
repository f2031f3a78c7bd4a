// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/featuresignal.h"

#include <Eigen/Core>

namespace mocapcut {

/**
 * Pieces every detector on the bone-angle signal needs, in one place so the
 * detectors only differ in how they find cuts.
 */
namespace detectorsupport {

/** Frames that have all 8 angles (frameCount, or fewer when the signal is short). */
int angleFrameCount(const FeatureSignal &features);

/**
 * The output skeleton of a detector: Q low-passed at cutoffHz for the chart (the
 * leading reference frames are left out of the filter and padded with its first
 * value, so the T-pose jump does not ring into the motion) and no candidates yet.
 */
DetectionOutput chartOutput(const FeatureSignal &features, double cutoffHz);

/** One frame of the 8 bone angles as a vector (radians). */
using AngleVector = Eigen::Matrix<double, kLimbBoneCount, 1>;
using AngleMatrix = Eigen::Matrix<double, kLimbBoneCount, kLimbBoneCount>;

AngleVector angleVector(const FeatureSignal &features, int frame);

/**
 * The fewest leading axes (at least 1, at most d - 1, so one is always left for the
 * residual) whose eigenvalues, sorted descending, hold `energy` of `total`.
 */
int axesHolding(const AngleVector &descending, double total, double energy);

/**
 * Running sum and scatter of bone-angle frames, so the PCA detectors get the mean and
 * covariance of a growing or sliding window in O(d^2) per frame instead of a refit.
 */
struct AngleMoments {
    AngleVector sum = AngleVector::Zero();
    AngleMatrix sq = AngleMatrix::Zero();
    int count = 0;

    void add(const AngleVector &x)
    {
        sum += x;
        sq.noalias() += x * x.transpose();
        ++count;
    }
    void remove(const AngleVector &x)
    {
        sum -= x;
        sq.noalias() -= x * x.transpose();
        --count;
    }
    /** Adds frames [first, last). */
    void addFrames(const FeatureSignal &features, int first, int last);
    AngleVector mean() const { return sum / count; }
    /** Covariance about the mean (divided by count), exactly symmetric. count must be > 0. */
    AngleMatrix covariance() const;
};

} // namespace detectorsupport
} // namespace mocapcut
