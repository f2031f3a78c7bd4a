// SPDX-License-Identifier: GPL-3.0-or-later
#include "changepointdetector.h"

#include "detectorsupport.h"
#include "featureextractor.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapcut {

namespace {

constexpr int kDims = 2 * kLimbBoneCount; // 8 angles + 8 scaled angular velocities

/** Sum of G over the square block [a, b) x [a, b) (G symmetric, row-major m x m). */
double blockSum(const std::vector<float> &g, int m, int a, int b)
{
    double s = 0.0;
    for (int i = a; i < b; ++i) {
        const float *row = g.data() + static_cast<size_t>(i) * static_cast<size_t>(m);
        for (int j = a; j < b; ++j)
            s += row[j];
    }
    return s;
}

/**
 * Box filter of every row of the m x m matrix, window [j - h, j + h] truncated at
 * the edges (mean of the samples that exist).
 */
void filterRows(std::vector<float> &g, int m, int h, std::vector<double> &prefix)
{
    prefix.assign(static_cast<size_t>(m) + 1, 0.0);
    for (int i = 0; i < m; ++i) {
        float *row = g.data() + static_cast<size_t>(i) * static_cast<size_t>(m);
        for (int j = 0; j < m; ++j)
            prefix[static_cast<size_t>(j) + 1] = prefix[static_cast<size_t>(j)] + row[j];
        for (int j = 0; j < m; ++j) {
            const int lo = std::max(0, j - h), hi = std::min(m, j + h + 1);
            row[j] = static_cast<float>((prefix[static_cast<size_t>(hi)] - prefix[static_cast<size_t>(lo)]) / (hi - lo));
        }
    }
}

/**
 * The same box filter down every column, in place: a running sum of the rows in the
 * window, with the overwritten original rows kept in a ring of h + 1 rows.
 */
void filterColumns(std::vector<float> &g, int m, int h, std::vector<double> &acc, std::vector<float> &ring)
{
    const size_t um = static_cast<size_t>(m);
    const int ringRows = h + 1;
    acc.assign(um, 0.0);
    ring.resize(static_cast<size_t>(ringRows) * um);
    for (int r = 0; r < std::min(m, h + 1); ++r) {
        const float *row = g.data() + static_cast<size_t>(r) * um;
        for (size_t j = 0; j < um; ++j)
            acc[j] += row[j];
    }
    for (int i = 0; i < m; ++i) {
        if (i > 0 && i + h < m) {
            const float *add = g.data() + static_cast<size_t>(i + h) * um; // not overwritten yet
            for (size_t j = 0; j < um; ++j)
                acc[j] += add[j];
        }
        float *slot = ring.data() + static_cast<size_t>(i % ringRows) * um;
        if (i - h - 1 >= 0) {
            // Row i - h - 1 lives in the slot row i is about to take.
            for (size_t j = 0; j < um; ++j)
                acc[j] -= slot[j];
        }
        float *row = g.data() + static_cast<size_t>(i) * um;
        std::copy(row, row + m, slot);
        const int lo = std::max(0, i - h), hi = std::min(m, i + h + 1);
        const double inv = 1.0 / (hi - lo);
        for (size_t j = 0; j < um; ++j)
            row[j] = static_cast<float>(acc[j] * inv);
    }
}

struct Scratch {
    std::vector<double> samples;
    std::vector<float> gram;
    std::vector<float> work;
    std::vector<float> pairs;
    std::vector<double> prefix;
    std::vector<double> acc;
    std::vector<float> ring;
    std::vector<double> s, f, diag, rowPrefix;
    std::vector<int> arg;
};

} // namespace

QString ChangePointDetector::id() const
{
    return QLatin1String(kId);
}

QString ChangePointDetector::displayName() const
{
    return QCoreApplication::translate("Detector", "Kernel change points (bone angles)");
}

double ChangePointDetector::minimumClipSeconds() const
{
    return ChangePointSettings().minSegmentSeconds;
}

QString ChangePointDetector::describeCandidate(const Candidate &c, double frameTime) const
{
    if (c.kind != Candidate::Kind::Score)
        return Detector::describeCandidate(c, frameTime);
    return QCoreApplication::translate("Detector", "movement changes at %1 s: pose distributions before and after differ by MMD\u00b2 %2; the cut saves %3\u00d7 the penalty (%4 s)")
        .arg(c.frame * frameTime, 0, 'f', 2)
        .arg(c.score, 0, 'f', 3)
        .arg(c.ratio, 0, 'f', 2)
        .arg(c.param, 0, 'f', 2);
}

double ChangePointDetector::confidence(const Candidate &c) const
{
    // ratio: the cost the cut saves, in penalties (>= 1 at every kept cut).
    return c.kind == Candidate::Kind::Score ? marginOver(c.ratio) : Detector::confidence(c);
}

ChangePointSettings ChangePointDetector::settingsFor(const DetectionParams &params)
{
    ChangePointSettings s;
    const double param = std::clamp(params.param, 0.0, 1.0);
    s.penaltySeconds *= std::pow(16.0, 0.5 - param);
    if (params.minGapSeconds > 0)
        s.minSegmentSeconds = params.minGapSeconds;
    return s;
}

namespace {

/** Where and how densely a take is analysed: samples of `step` frames after the reference pose. */
struct Sampling {
    int n = 0;        ///< frames of the take
    int skip = 0;     ///< leading reference (T-pose) frames left out
    int step = 1;     ///< frames per sample
    int m = 0;        ///< samples
    double ts = 0.0;  ///< seconds per sample
};

/**
 * Samples at ~analysisRateHz: the mean angles of each block of `step` frames, then the
 * angular velocity by central differences (one-sided at the ends) times velocitySeconds;
 * its magnitude unless signedVelocity (ChangePointSettings says why).
 */
void sampleFeatures(const FeatureSignal &features, const Sampling &sp, const ChangePointSettings &settings, Scratch &sc)
{
    const int m = sp.m;
    sc.samples.assign(static_cast<size_t>(m) * kDims, 0.0);
    for (int j = 0; j < m; ++j) {
        const int first = sp.skip + j * sp.step, last = std::min(sp.n, first + sp.step);
        double *x = sc.samples.data() + static_cast<size_t>(j) * kDims;
        for (int fr = first; fr < last; ++fr)
            for (int k = 0; k < kLimbBoneCount; ++k)
                x[k] += features.angle(fr, k);
        for (int k = 0; k < kLimbBoneCount; ++k)
            x[k] /= (last - first);
    }
    for (int j = 0; j < m; ++j) {
        const int jl = std::max(0, j - 1), jr = std::min(m - 1, j + 1);
        const double dt = (jr - jl) * sp.ts;
        double *x = sc.samples.data() + static_cast<size_t>(j) * kDims;
        const double *l = sc.samples.data() + static_cast<size_t>(jl) * kDims;
        const double *r = sc.samples.data() + static_cast<size_t>(jr) * kDims;
        for (int k = 0; k < kLimbBoneCount; ++k) {
            const double v = dt > 0 ? settings.velocitySeconds * (r[k] - l[k]) / dt : 0.0;
            x[kLimbBoneCount + k] = settings.signedVelocity ? v : std::abs(v);
        }
    }
}

double squaredDistance(const double *x, const double *y)
{
    double d2 = 0.0;
    for (int k = 0; k < kDims; ++k) {
        const double d = x[k] - y[k];
        d2 += d * d;
    }
    return d2;
}

/**
 * Squared distances of the samples [first, first + m) into sc.gram (m x m), and, when
 * `pairs` is set, every pair i < j into sc.pairs.
 */
void squaredDistances(int first, int m, bool pairs, Scratch &sc)
{
    const size_t um = static_cast<size_t>(m);
    sc.gram.resize(um * um);
    sc.pairs.clear();
    if (pairs)
        sc.pairs.reserve(um * (um - 1) / 2);
    const double *base = sc.samples.data() + static_cast<size_t>(first) * kDims;
    for (int i = 0; i < m; ++i) {
        const double *xi = base + static_cast<size_t>(i) * kDims;
        sc.gram[static_cast<size_t>(i) * um + static_cast<size_t>(i)] = 0.0f;
        for (int j = i + 1; j < m; ++j) {
            const float v = static_cast<float>(squaredDistance(xi, base + static_cast<size_t>(j) * kDims));
            sc.gram[static_cast<size_t>(i) * um + static_cast<size_t>(j)] = v;
            sc.gram[static_cast<size_t>(j) * um + static_cast<size_t>(i)] = v;
            if (pairs)
                sc.pairs.push_back(v);
        }
    }
}

/** 1 / the median of sc.pairs, or 0 when the pose never changes (nothing to cut). */
float inverseMedian(Scratch &sc)
{
    if (sc.pairs.empty())
        return 0.0f;
    auto mid = sc.pairs.begin() + static_cast<std::ptrdiff_t>(sc.pairs.size() / 2);
    std::nth_element(sc.pairs.begin(), mid, sc.pairs.end());
    const double median = *mid;
    if (!(median > 1e-12))
        return 0.0f;
    return static_cast<float>(1.0 / median);
}

/** sc.gram (squared distances) becomes the Gaussian kernel exp(-d^2 / median). */
void applyKernel(float invMedian, Scratch &sc)
{
    for (float &v : sc.gram)
        v = std::exp(-v * invMedian);
}

/**
 * The bandwidth of a take longer than the analysis window: the median squared distance over
 * every pair of `count` samples spread evenly over the take (indices round(linspace(0, m - 1,
 * count))), so every window of the take uses the same kernel. Returns 1 / median or 0.
 */
float takeInverseMedian(int m, int count, Scratch &sc)
{
    std::vector<int> idx(static_cast<size_t>(count));
    const double spacing = static_cast<double>(m - 1) / (count - 1);
    for (int k = 0; k < count; ++k)
        idx[static_cast<size_t>(k)] = static_cast<int>(std::nearbyint(k * spacing)); // half to even, as numpy
    sc.pairs.clear();
    sc.pairs.reserve(static_cast<size_t>(count) * static_cast<size_t>(count - 1) / 2);
    for (int a = 0; a < count; ++a) {
        const double *xa = sc.samples.data() + static_cast<size_t>(idx[static_cast<size_t>(a)]) * kDims;
        for (int b = a + 1; b < count; ++b)
            sc.pairs.push_back(static_cast<float>(squaredDistance(xa, sc.samples.data() + static_cast<size_t>(idx[static_cast<size_t>(b)]) * kDims)));
    }
    return inverseMedian(sc);
}

/**
 * Windowed kernel mean embeddings: G = B K B^T with B the box filter of +-h samples.
 * With several scales, G is the mean of B_s K B_s^T over octave-spaced windows: the kernel
 * of the concatenated (scaled) embeddings, so a cut must pay off at every scale on average.
 */
void windowedEmbedding(const Sampling &sp, int firstSample, const ChangePointSettings &settings, float invMedian, Scratch &sc)
{
    const int m = sp.m;
    const size_t um = static_cast<size_t>(m);
    const int scales = std::max(1, settings.windowScales);
    if (scales == 1) {
        const int h = std::max(0, static_cast<int>(std::lround(settings.windowSeconds / sp.ts)) / 2);
        if (h > 0) {
            filterRows(sc.gram, m, h, sc.prefix);
            filterColumns(sc.gram, m, h, sc.acc, sc.ring);
        }
        return;
    }
    sc.work = sc.gram; // K
    const double first = settings.windowSeconds / std::pow(2.0, 0.5 * (scales - 1));
    for (int k = 0; k < scales; ++k) {
        const int hk = std::max(0, static_cast<int>(std::lround(first * std::pow(2.0, k) / sp.ts)) / 2);
        if (k > 1) {
            // The kernel again for this scale (sc.gram holds the running sum; after the
            // first scale's swap sc.work still holds K, so the second scale reuses it).
            for (int i = 0; i < m; ++i) {
                const double *base = sc.samples.data() + static_cast<size_t>(firstSample) * kDims;
                const double *xi = base + static_cast<size_t>(i) * kDims;
                float *row = sc.work.data() + static_cast<size_t>(i) * um;
                for (int j = 0; j < m; ++j)
                    row[j] = std::exp(-static_cast<float>(squaredDistance(xi, base + static_cast<size_t>(j) * kDims)) * invMedian);
            }
        }
        if (hk > 0) {
            filterRows(sc.work, m, hk, sc.prefix);
            filterColumns(sc.work, m, hk, sc.acc, sc.ring);
        }
        if (k == 0) {
            sc.gram.swap(sc.work);
            sc.work.resize(um * um);
        } else {
            for (size_t i = 0; i < um * um; ++i)
                sc.gram[i] += sc.work[i];
        }
    }
    const float inv = 1.0f / static_cast<float>(scales);
    for (float &v : sc.gram)
        v *= inv;
}

/**
 * Exact penalised segmentation: F[b] = min_a F[a] + cost(a, b) + penalty, with
 * cost(a, b) = ts * (sum_i G_ii - S(a, b) / (b - a)) over samples [a, b) and S the
 * block sum, kept incrementally per a as b grows (O(m^2) time, O(m) extra memory).
 * Returns the segment bounds 0, c1, ..., m.
 */
std::vector<int> segment(int m, double ts, int minLen, double pen, Scratch &sc)
{
    const size_t um = static_cast<size_t>(m);
    const double inf = std::numeric_limits<double>::infinity();
    sc.s.assign(um + 1, 0.0);
    sc.f.assign(um + 1, inf);
    sc.arg.assign(um + 1, 0);
    sc.diag.assign(um + 1, 0.0);
    sc.rowPrefix.assign(um + 1, 0.0);
    for (int i = 0; i < m; ++i)
        sc.diag[static_cast<size_t>(i) + 1] = sc.diag[static_cast<size_t>(i)] + sc.gram[static_cast<size_t>(i) * um + static_cast<size_t>(i)];
    sc.f[0] = -pen;
    for (int b = 1; b <= m; ++b) {
        const float *g = sc.gram.data() + static_cast<size_t>(b - 1) * um; // row b-1 = column b-1
        for (int i = 0; i < b - 1; ++i)
            sc.rowPrefix[static_cast<size_t>(i) + 1] = sc.rowPrefix[static_cast<size_t>(i)] + g[i];
        const double total = sc.rowPrefix[static_cast<size_t>(b) - 1];
        const double gbb = g[b - 1];
        for (int a = 0; a < b; ++a)
            sc.s[static_cast<size_t>(a)] += 2.0 * (total - sc.rowPrefix[static_cast<size_t>(a)]) + gbb;
        double best = inf;
        int bestA = 0;
        for (int a = 0; a <= b - minLen; ++a) {
            if (a != 0 && a < minLen)
                continue;
            const double fa = sc.f[static_cast<size_t>(a)];
            if (fa == inf)
                continue;
            const double cost = ts * ((sc.diag[static_cast<size_t>(b)] - sc.diag[static_cast<size_t>(a)]) - sc.s[static_cast<size_t>(a)] / (b - a));
            const double v = fa + cost + pen;
            if (v < best) {
                best = v;
                bestA = a;
            }
        }
        sc.f[static_cast<size_t>(b)] = best;
        sc.arg[static_cast<size_t>(b)] = bestA;
    }
    std::vector<int> bounds{m};
    for (int b = m; b > 0;) {
        b = sc.arg[static_cast<size_t>(b)];
        bounds.push_back(b);
    }
    std::reverse(bounds.begin(), bounds.end());
    return bounds;
}

/** A candidate per inner bound, with its evidence: MMD^2 between the neighbouring clips and the cost the cut saves. */
CandidateList candidatesAt(const std::vector<int> &bounds, const Sampling &sp, double pen, const Scratch &sc)
{
    CandidateList out;
    for (size_t k = 1; k + 1 < bounds.size(); ++k) {
        const int a = bounds[k - 1], c = bounds[k], b = bounds[k + 1];
        const double l1 = c - a, l2 = b - c;
        const double sl = blockSum(sc.gram, sp.m, a, c), sr = blockSum(sc.gram, sp.m, c, b), sab = blockSum(sc.gram, sp.m, a, b);
        const double cross = 0.5 * (sab - sl - sr);
        const double mmd2 = sl / (l1 * l1) + sr / (l2 * l2) - 2.0 * cross / (l1 * l2);
        const double gain = sp.ts * (sl / l1 + sr / l2 - sab / (l1 + l2));
        Candidate cand;
        cand.frame = sp.skip + c * sp.step;
        cand.kind = Candidate::Kind::Score;
        cand.score = static_cast<float>(std::max(0.0, mmd2));
        cand.ratio = static_cast<float>(pen > 0 ? gain / pen : 0.0);
        cand.param = static_cast<float>(pen);
        cand.detector = QLatin1String(ChangePointDetector::kId);
        out.push_back(cand);
    }
    return out;
}

} // namespace

namespace {

/** One segmentation per penalty of the embedding in sc; candidates in frames. */
std::vector<CandidateList> segmentAt(const Sampling &sp, int minLen, const std::vector<double> &penalties, Scratch &sc)
{
    std::vector<CandidateList> out;
    for (double pen : penalties)
        out.push_back(candidatesAt(segment(sp.m, sp.ts, minLen, pen, sc), sp, pen, sc));
    return out;
}

/** Segments the samples [first, first + window.m) with the take's kernel, at each penalty; candidates in frames. */
std::vector<CandidateList> segmentWindow(const Sampling &window, int first, const ChangePointSettings &settings, float invMedian, int minLen,
                                         const std::vector<double> &penalties, Scratch &sc)
{
    squaredDistances(first, window.m, false, sc);
    applyKernel(invMedian, sc);
    windowedEmbedding(window, first, settings, invMedian, sc);
    return segmentAt(window, minLen, penalties, sc);
}

} // namespace

CandidateList ChangePointDetector::detectCuts(const FeatureSignal &features, const ChangePointSettings &settings)
{
    return detectCutsAtPenalties(features, settings, {settings.penaltySeconds}).front();
}

std::vector<CandidateList> ChangePointDetector::detectCutsAtPenalties(const FeatureSignal &features, const ChangePointSettings &settings,
                                                                      const std::vector<double> &penalties)
{
    const std::vector<CandidateList> none(penalties.size());
    Sampling sp;
    sp.n = detectorsupport::angleFrameCount(features);
    if (penalties.empty() || sp.n < 2 || !(features.frameTime > 0) || !(settings.analysisRateHz > 0))
        return none;
    sp.skip = std::min(leadingReferenceFrames(features), sp.n - 1);
    const int frames = sp.n - sp.skip;
    sp.step = std::max(1, static_cast<int>(std::lround(1.0 / (settings.analysisRateHz * features.frameTime))));
    sp.m = (frames + sp.step - 1) / sp.step;
    sp.ts = sp.step * features.frameTime;
    const int minLen = std::max(1, static_cast<int>(std::lround(settings.minSegmentSeconds / sp.ts)));
    if (sp.m < 2 * minLen)
        return none;

    thread_local Scratch sc;
    sampleFeatures(features, sp, settings, sc);
    const int window = std::max(16, settings.maxSamples);
    if (sp.m <= window) {
        // One exact segmentation of the whole take.
        squaredDistances(0, sp.m, true, sc);
        const float invMedian = inverseMedian(sc);
        if (invMedian == 0.0f)
            return none; // the pose never changes: nothing to cut
        applyKernel(invMedian, sc);
        windowedEmbedding(sp, 0, settings, invMedian, sc);
        return segmentAt(sp, minLen, penalties, sc);
    }

    // A long take keeps the full analysis rate: overlapping windows of `window` samples, each
    // segmented exactly with the take's one kernel; a window keeps the cuts in its middle
    // (the penalised segmentation is local, and the overlap is longer than any clip).
    const float invMedian = takeInverseMedian(sp.m, window, sc);
    if (invMedian == 0.0f)
        return none;
    const int overlap = std::clamp(settings.windowOverlapSamples, 0, window / 2);
    const int hop = window - overlap;
    std::vector<int> starts;
    for (int s = 0; s < sp.m - window; s += hop)
        starts.push_back(s);
    starts.push_back(sp.m - window);
    std::vector<CandidateList> out(penalties.size());
    for (size_t k = 0; k < starts.size(); ++k) {
        const int start = starts[k];
        const bool last = k + 1 == starts.size();
        int lo = k == 0 ? 0 : start + overlap / 2;
        const int hi = last ? sp.m : start + window - overlap / 2;
        if (last && k > 0)
            lo = std::max(lo, starts[k - 1] + window - overlap / 2);
        Sampling w = sp;
        w.m = window;
        w.skip = sp.skip + start * sp.step;
        const std::vector<CandidateList> cuts = segmentWindow(w, start, settings, invMedian, minLen, penalties, sc);
        for (size_t p = 0; p < cuts.size(); ++p)
            for (const Candidate &c : cuts[p]) {
                const int sample = (c.frame - sp.skip) / sp.step;
                if (sample >= lo && sample < hi)
                    out[p].push_back(c);
            }
    }
    return out;
}

DetectionOutput ChangePointDetector::detect(const FeatureSignal &features, const DetectionParams &params) const
{
    // The chart shows filtered Q as for the swing rule; the cuts come from the 8-D signal.
    DetectionOutput out = detectorsupport::chartOutput(features, params.cutoffHz);
    if (!out.filtered.empty())
        out.candidates = detectCuts(features, settingsFor(params));
    return out;
}

} // namespace mocapcut
