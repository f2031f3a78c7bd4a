// SPDX-License-Identifier: GPL-3.0-or-later
#include "loopfinder.h"

#include "cycleperiod.h"
#include "featureextractor.h"
#include "posedistance.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapcut {

namespace {

/** Per-frame terms of one coarse grid frame, prefix-summed along the grid. */
struct FrameTerms {
    double a = 0, b = 0, norm = 0;
};

/** Frame-pair terms of one lag's diagonal, prefix-summed along the grid. */
struct PairTerms {
    double dot = 0, cross = 0, vertical = 0;
};

/**
 * The clip's median frame-to-frame distance (clouds indices [from, to]) by the metric of
 * PoseClouds::distance() with these window arguments (halfWindow 0: the single-frame pose
 * distance the seam jump uses; the search's window: the unit of its seam metric).
 * steps is the caller's buffer, reused.
 */
double medianStep(const PoseClouds &clouds, int from, int to, int halfWindow, int step, std::vector<double> &steps)
{
    steps.clear();
    for (int f = from; f < to; ++f)
        steps.push_back(clouds.distance(f, f + 1, halfWindow, step));
    if (steps.empty())
        return 0.0;
    const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), mid, steps.end());
    return *mid;
}

/** Root-relative joint positions of clouds frames [from, from + n*step), one every `step` frames (n x 3*points). */
std::vector<float> coarsePositions(const PoseClouds &clouds, int from, int step, int n)
{
    const size_t dims = static_cast<size_t>(clouds.pointCount()) * 3;
    std::vector<float> out(static_cast<size_t>(std::max(0, n)) * dims);
    float *dst = out.data();
    for (int u = 0; u < n; ++u, dst += dims) {
        const float *x = clouds.coordinates(from + u * step);
        std::copy(x, x + dims, dst);
    }
    return out;
}

/** Box-averaged bone angles of frames [from, to], one sample per `step` frames (n x 8). */
std::vector<float> coarseAngles(const FeatureSignal &features, int from, int to, int step, int &n)
{
    n = (to - from + 1) / step;
    std::vector<float> out(static_cast<size_t>(std::max(0, n)) * kLimbBoneCount, 0.0f);
    float *dst = out.data();
    for (int u = 0; u < n; ++u, dst += kLimbBoneCount) {
        for (int k = 0; k < step; ++k)
            for (size_t d = 0; d < kLimbBoneCount; ++d)
                dst[d] += features.angle(from + u * step + k, static_cast<int>(d));
        for (size_t d = 0; d < kLimbBoneCount; ++d)
            dst[d] /= static_cast<float>(step);
    }
    return out;
}

/**
 * The search of one candidate period over clouds: per cycle count the coarse optimum of
 * the seam metric on the grid, refined at full frame rate. Owns the grid's buffers, sized
 * once, so the loops over lags and starts do not allocate.
 */
class SeamSearch {
public:
    SeamSearch(const PoseClouds &clouds, int sLo, int sHi, int step, int half)
        : mClouds(clouds), mSLo(sLo), mSHi(sHi), mStep(step), mHalf(half),
          mBase(sLo % step), mGridCount((clouds.frameCount() - 1 - sLo % step) / step + 1),
          mFramePrefix(static_cast<size_t>(mGridCount) + 1), mPairPrefix(static_cast<size_t>(mGridCount) + 1)
    {
        FrameTerms *prefix = mFramePrefix.data(); // prefix[u]: the sums over grid frames [0, u)
        for (int u = 0; u < mGridCount; ++u) {
            AlignmentSums s;
            clouds.frameTerms(mBase + u * step, true, s);
            const FrameTerms &prev = prefix[u];
            prefix[u + 1] = {prev.a + s.pa, prev.b + s.pb, prev.norm + s.pNorm};
        }
    }

    /** The best loop of k cycles of `cycle` frames (loop.last < loop.first when none fits). */
    LoopCandidate search(double cycle, int k)
    {
        LoopCandidate best{k, 0, -1, std::numeric_limits<double>::infinity()};
        const int frames = mClouds.frameCount();
        const int clipFrames = mSHi - mSLo + 1;
        const double slack = cycle / 3.0;  // a loop of k cycles is k periods +- a third of one
        const int lMin = std::max(2, static_cast<int>(std::ceil(k * cycle - slack)));
        const int lMax = std::min({clipFrames, frames - 1 - mSLo, static_cast<int>(std::floor(k * cycle + slack))});
        if (lMin > lMax)
            return best;
        double bestCost = std::numeric_limits<double>::infinity();
        int bestU = -1, bestLag = 0;
        const double points = mClouds.pointCount();
        const FrameTerms *framePrefix = mFramePrefix.data();
        PairTerms *pairPrefix = mPairPrefix.data();
        for (int lag = (lMin + mStep - 1) / mStep; lag * mStep <= lMax; ++lag) {
            const int length = lag * mStep;
            const int lastStart = mSHi - length + 1;  // the loop ends inside the clip
            if (frames - 1 - mBase - length < 0 || lastStart < mSLo)
                continue;
            const int uMax = (frames - 1 - mBase - length) / mStep;  // last grid frame whose partner is in the clouds
            for (int u = 0; u <= uMax; ++u) {
                double dot, cross, vertical;
                mClouds.crossTerms(mBase + u * mStep, mBase + u * mStep + length, dot, cross, vertical);
                const PairTerms &prev = pairPrefix[u];
                pairPrefix[u + 1] = {prev.dot + dot, prev.cross + cross, prev.vertical + vertical};
            }
            const int uLast = std::min(uMax, (lastStart - mBase) / mStep);
            for (int u = (mSLo - mBase) / mStep; u <= uLast; ++u) {
                const int k0 = std::max(-mHalf, -u), k1 = std::min(mHalf, uMax - u);
                const int a = u + k0, b = u + k1 + 1;
                const int qa = a + lag, qb = b + lag;
                AlignmentSums s;
                s.points = double(k1 - k0 + 1) * points;
                s.dot = pairPrefix[b].dot - pairPrefix[a].dot;
                s.cross = pairPrefix[b].cross - pairPrefix[a].cross;
                s.vertical = pairPrefix[b].vertical - pairPrefix[a].vertical;
                s.pa = framePrefix[b].a - framePrefix[a].a;
                s.pb = framePrefix[b].b - framePrefix[a].b;
                s.pNorm = framePrefix[b].norm - framePrefix[a].norm;
                s.qa = framePrefix[qb].a - framePrefix[qa].a;
                s.qb = framePrefix[qb].b - framePrefix[qa].b;
                s.qNorm = framePrefix[qb].norm - framePrefix[qa].norm;
                const double cost = s.alignedMeanSquare();
                if (cost < bestCost) {
                    bestCost = cost;
                    bestU = u;
                    bestLag = lag;
                }
            }
        }
        if (bestU < 0)
            return best;
        // Full frame rate around the coarse optimum (the same metric, sampled finer).
        const int s0 = mBase + bestU * mStep, l0 = bestLag * mStep;
        for (int s = std::max(mSLo, s0 - mStep + 1); s <= s0 + mStep - 1; ++s) {
            for (int length = std::max(lMin, l0 - mStep + 1); length <= std::min(lMax, l0 + mStep - 1); ++length) {
                if (s + length - 1 > mSHi || s + length >= frames)
                    continue;
                const double metric = mClouds.distance(s, s + length, mHalf, mStep);
                if (metric < best.seamMetric) {
                    best.first = s;
                    best.last = s + length - 1;
                    best.seamMetric = metric;
                }
            }
        }
        return best;
    }

private:
    const PoseClouds &mClouds;
    const int mSLo, mSHi, mStep, mHalf, mBase, mGridCount;
    std::vector<FrameTerms> mFramePrefix;
    std::vector<PairTerms> mPairPrefix;
};

/** The coarse grid of the search: one sample every `step` frames, seam windows of +-halfWindow samples. */
struct SearchGrid {
    int step = 1;
    int halfWindow = 1;
    int reach() const { return halfWindow * step; } ///< frames a window reaches on each side
};

SearchGrid searchGrid(double frameTime, const LoopOptions &options)
{
    SearchGrid grid;
    grid.step = std::max(1, static_cast<int>(std::lround(1.0 / (frameTime * options.sampleRate))));
    grid.halfWindow = std::max(1, static_cast<int>(std::lround(options.windowSeconds / 2.0 / (grid.step * frameTime))));
    return grid;
}

/** Why frames [first, last] of the take cannot be searched (translated), or empty. */
QString rangeProblem(const Motion &motion, const FeatureSignal &features, int first, int last)
{
    const int frames = motion.frameCount();
    if (frames == 0 || first < 0 || last >= frames || last <= first)
        return QCoreApplication::translate("LoopFinder", "Frames %1-%2 are not a range inside the take (0-%3).")
            .arg(first).arg(last).arg(frames - 1);
    if (features.frameCount != frames || features.angles.size() != static_cast<size_t>(frames) * kLimbBoneCount)
        return QCoreApplication::translate("LoopFinder", "The take has no bone-angle features to find its cycles in.");
    return {};
}

/**
 * Candidate periods (grid samples): the cycle finder on the bone angles (rotation-invariant, what
 * the similarity search uses) and on the root-relative joint positions (which also see movements
 * that keep the limb-to-spine angles, such as a twist of the trunk) of frames [lo, last] (clouds
 * index sLo = frame lo). A peak may lie up to two thirds into the clip: two cycles are enough to loop one.
 */
std::vector<CyclePeriod> candidatePeriods(const FeatureSignal &features, const PoseClouds &clouds, int lo, int last, int sLo,
                                          const SearchGrid &grid, double frameTime, const LoopOptions &options)
{
    const double sampleSeconds = grid.step * frameTime;
    const int minLag = std::max(2, static_cast<int>(std::ceil(options.minPeriodSeconds / sampleSeconds)));
    const int maxLagCap = static_cast<int>(std::floor(options.maxPeriodSeconds / sampleSeconds));
    int samples = 0;
    const std::vector<float> angles = coarseAngles(features, lo, last, grid.step, samples);
    const int maxLag = std::min(maxLagCap, 2 * samples / 3);
    const int dims = 3 * clouds.pointCount();
    const std::vector<float> positions = coarsePositions(clouds, sLo, grid.step, samples);
    return {detectPeriod(angles.data(), samples, kLimbBoneCount, kLimbBoneCount, minLag, maxLag),
            detectPeriod(positions.data(), samples, dims, dims, minLag, maxLag)};
}

/**
 * The best loop of each whole number of cycles of each cyclic period (options.cycles of them
 * when set), as take frames (clouds index + cloudFirst), each loop once.
 */
std::vector<LoopCandidate> wholeCycleLoops(SeamSearch &search, const std::vector<CyclePeriod> &periods, int clipFrames,
                                           int cloudFirst, const SearchGrid &grid, const LoopOptions &options)
{
    std::vector<LoopCandidate> loops;
    const auto cyclic = [&](const CyclePeriod &period) { return period.isCyclic(options.minPeriodicity, options.minPeriodContrast); };
    for (size_t index = 0; index < periods.size(); ++index) {
        const CyclePeriod &period = periods[index];
        if (!cyclic(period))
            continue;
        // Both finders often agree: the same period would give the same candidates twice.
        if (index > 0 && periods[0].period == period.period && cyclic(periods[0]))
            continue;
        const double cycle = double(period.period) * grid.step;
        const int lastCycles = options.cycles > 0 ? options.cycles
                                                  : std::min(options.maxCycles, static_cast<int>(std::floor((clipFrames + cycle / 3.0) / cycle)));
        for (int cycles = options.cycles > 0 ? options.cycles : 1; cycles <= lastCycles; ++cycles) {
            LoopCandidate loop = search.search(cycle, cycles);
            if (loop.last < loop.first)
                continue;
            loop.first += cloudFirst;
            loop.last += cloudFirst;
            loop.periodFrames = cycle;
            // Two near-equal periods can lead to the same loop: list it once.
            const bool known = std::any_of(loops.begin(), loops.end(), [&](const LoopCandidate &other) {
                return other.first == loop.first && other.last == loop.last;
            });
            if (!known)
                loops.push_back(loop);
        }
    }
    return loops;
}

/**
 * The longest loop whose seam is at most `margin` rougher than the smoothest one; loops sorted by
 * length (the last one that qualifies). Not empty.
 */
const LoopCandidate &chooseLoop(const std::vector<LoopCandidate> &loops, double margin)
{
    double smoothest = std::numeric_limits<double>::infinity();
    for (const LoopCandidate &loop : loops)
        smoothest = std::min(smoothest, loop.seamMetric);
    const LoopCandidate *chosen = &loops.front();
    for (const LoopCandidate &loop : loops)
        if (loop.seamMetric <= smoothest + margin + 1e-12)
            chosen = &loop;
    return *chosen;
}

} // namespace

LoopProposal findLoop(const Take &take, const FeatureSignal &features, int first, int last, const LoopOptions &options)
{
    LoopProposal out;
    const Motion &motion = take.motion;
    out.reason = rangeProblem(motion, features, first, last);
    if (!out.reason.isEmpty())
        return out;
    const int frames = motion.frameCount();
    // A leading T-pose frame is not part of any cycle (see leadingReferenceFrames()).
    const int reference = leadingReferenceFrames(features);
    const int lo = std::max(first, std::min(reference, last - 1));
    const double frameTime = motion.frameTime() > 0 ? motion.frameTime() : 1.0 / 120.0;
    const SearchGrid grid = searchGrid(frameTime, options);

    // The windows around the seam may look a little past the clip (the frame after the
    // loop's last one is compared with its first), never at the reference frame.
    PoseClouds clouds;
    const int cloudFirst = std::max(std::min(reference, lo), lo - grid.reach());
    clouds.build(take.skeleton, motion, take.upAxis, cloudFirst, std::min(frames - 1, last + 1 + grid.reach()));
    const int sLo = clouds.indexOf(lo);
    const int sHi = clouds.indexOf(last);
    std::vector<double> steps;
    steps.reserve(static_cast<size_t>(std::max(0, sHi - sLo)));
    out.medianStep = medianStep(clouds, sLo, sHi, 0, 1, steps);
    out.medianMetricStep = medianStep(clouds, sLo, sHi, grid.halfWindow, grid.step, steps);
    out.naiveSeamJump = clouds.distance(sHi, sLo);

    const std::vector<CyclePeriod> periods = candidatePeriods(features, clouds, lo, last, sLo, grid, frameTime, options);
    for (const CyclePeriod &period : periods)
        out.periodicity = std::max(out.periodicity, period.strength);
    SeamSearch search(clouds, sLo, sHi, grid.step, grid.halfWindow);
    out.candidates = wholeCycleLoops(search, periods, sHi - sLo + 1, cloudFirst, grid, options);
    if (out.candidates.empty()) {
        out.reason = QCoreApplication::translate("LoopFinder", "No repeating cycle found in frames %1-%2.").arg(first).arg(last);
        if (options.cycles > 0 && out.periodicity > 0)
            out.reason = QCoreApplication::translate("LoopFinder", "Frames %1-%2 are too short for %n cycle(s).", nullptr, options.cycles)
                             .arg(first).arg(last);
        return out;
    }
    std::sort(out.candidates.begin(), out.candidates.end(), [](const LoopCandidate &a, const LoopCandidate &b) {
        return a.frameCount() != b.frameCount() ? a.frameCount() < b.frameCount() : a.seamMetric < b.seamMetric;
    });
    // With automatic cycles, a longer loop is worth a seam up to preferLongerWithinSteps frame steps rougher.
    const double margin = options.cycles > 0 ? 0.0 : options.preferLongerWithinSteps * out.medianMetricStep;
    const LoopCandidate &chosen = chooseLoop(out.candidates, margin);
    out.found = true;
    out.first = chosen.first;
    out.last = chosen.last;
    out.cycles = chosen.cycles;
    out.periodFrames = chosen.periodFrames;
    out.seamMetric = chosen.seamMetric;
    out.seamJump = clouds.distance(clouds.indexOf(out.last), clouds.indexOf(out.first));
    return out;
}

} // namespace mocapcut
