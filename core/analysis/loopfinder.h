// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/featuresignal.h"
#include "model/take.h"

#include <QString>
#include <vector>

namespace mocapcut {

/** Options of findLoop(). Times in seconds so 30 and 120 fps takes behave alike. */
struct LoopOptions {
    int cycles = 0;                  ///< whole cycles the loop spans; 0 = the finder chooses
    double windowSeconds = 0.2;      ///< length of the windows the seam metric compares (Kovar et al.: ~1/3 s)
    double sampleRate = 30.0;        ///< window sampling and coarse search rate (Hz)
    double minPeriodSeconds = 0.3;   ///< shortest cycle considered
    double maxPeriodSeconds = 6.0;   ///< longest cycle considered (bounds the autocorrelation's cost)
    float minPeriodicity = 0.5f;     ///< autocorrelation peak that makes a clip cyclic (CyclePeriod::isCyclic)
    float minPeriodContrast = 0.3f;  ///< ... and how far it must rise above the dip before it
    /**
     * With cycles == 0: the longest loop whose seam metric exceeds the smoothest
     * loop's by at most this many of the clip's median frame-to-frame steps (the same windowed
     * metric between consecutive frames) is proposed. An additive margin in the motion's own
     * unit, not a factor of the smallest cost: a seam that is worse by less than one frame's
     * change cannot be told apart, whether the smoothest seam is very good or poor, and more
     * cycles keep more of the performance's variety.
     */
    double preferLongerWithinSteps = 1.0;
    int maxCycles = 32;              ///< with cycles == 0: most cycles tried (bounds the time on long clips)
};

/** The best loop of one cycle count of one candidate period (findLoop() reports every one it tried). */
struct LoopCandidate {
    int cycles = 0;
    int first = 0;          ///< first frame of the loop
    int last = -1;          ///< last frame; playback goes last -> first
    double seamMetric = 0;  ///< transition metric of the seam (RMS point distance over the windows, file units)
    double periodFrames = 0;  ///< the candidate period it is a whole number of

    int frameCount() const { return last - first + 1; }
};

/** What findLoop() proposes for a clip, and the numbers to judge it by. */
struct LoopProposal {
    bool found = false;
    QString reason;              ///< translated, when nothing is proposed
    int first = 0;               ///< loop frames [first, last] of the take, inside the clip
    int last = -1;
    int cycles = 0;
    double periodFrames = 0;     ///< the autocorrelation period, in frames
    float periodicity = 0;       ///< its autocorrelation peak (1 = exact repetition)
    double seamMetric = 0;       ///< transition metric of the seam, what the search minimises
    double seamJump = 0;         ///< pose distance last -> first (heading-aligned RMS joint distance)
    double medianStep = 0;       ///< the clip's median frame-to-frame pose distance, same measure
    double medianMetricStep = 0; ///< the clip's median seam metric between consecutive frames (the unit of preferLongerWithinSteps)
    double naiveSeamJump = 0;    ///< pose distance of the clip's own last frame -> its first frame
    std::vector<LoopCandidate> candidates;  ///< the best loop per candidate period and cycle count, shortest first

    int frameCount() const { return last - first + 1; }
    /** Seam jump in units of the clip's median frame-to-frame change (1 = as smooth as the motion itself). */
    double seamRatio() const { return medianStep > 0 ? seamJump / medianStep : 0.0; }
    double naiveSeamRatio() const { return medianStep > 0 ? naiveSeamJump / medianStep : 0.0; }
};

/**
 * Finds the range of a whole number of cycles inside frames [first, last] of a take
 * whose seam (last frame -> first frame) is smoothest.
 *
 * The cycle length comes from the autocorrelation of the bone-angle features
 * (detectPeriod(), the same cycle finder the similarity search uses); a clip without a
 * clear peak is refused ("no repeating cycle found"). For K cycles the loop length is
 * searched within a third of a period of K periods, and every start: the seam of a loop
 * [s, s+L-1] is smooth when frame s looks like the frame that would follow the loop's
 * last one, so the cost is the transition metric of Kovar, Gleicher & Pighin between
 * frames s and s+L (root-relative joint positions over a short window around each, after
 * the optimal rotation about the vertical and ground-plane translation, in closed form;
 * PoseClouds). The search runs on a coarse grid (sampleRate) with the window's sums
 * accumulated along each lag's diagonal, then refines the best start and length of each
 * cycle count at full frame rate.
 *
 * Allocates its buffers once per call; the search loops do not allocate (its time on a
 * 10-s clip: bench_loopfinder, docs/PERFORMANCE.md, "Measurements behind the code").
 */
LoopProposal findLoop(const Take &take, const FeatureSignal &features, int first, int last,
                      const LoopOptions &options = {});

} // namespace mocapcut
