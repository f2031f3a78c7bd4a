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
double blockSum(const std::vector<float> &g, size_t m, size_t a, size_t b)
{
    double s = 0.0;
    for (size_t i = a; i < b; ++i) {
        const float *row = g.data() + i * m;
        for (size_t j = a; j < b; ++j)
            s += row[j];
    }
    return s;
}

/**
 * Box filter of every row of the m x m matrix, window [j - h, j + h] truncated at
 * the edges (mean of the samples that exist).
 */
void filterRows(std::vector<float> &g, size_t m, size_t h, std::vector<double> &prefix)
{
    prefix.assign(m + 1, 0.0);
    for (size_t i = 0; i < m; ++i) {
        float *row = g.data() + i * m;
        for (size_t j = 0; j < m; ++j)
            prefix[j + 1] = prefix[j] + row[j];
        for (size_t j = 0; j < m; ++j) {
            const size_t lo = j > h ? j - h : 0, hi = std::min(m, j + h + 1);
            row[j] = static_cast<float>((prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo));
        }
    }
}

/**
 * The same box filter down every column, in place: a running sum of the rows in the
 * window, with the overwritten original rows kept in a ring of h + 1 rows.
 */
void filterColumns(std::vector<float> &g, size_t m, size_t h, std::vector<double> &acc, std::vector<float> &ring)
{
    const size_t ringRows = h + 1;
    acc.assign(m, 0.0);
    ring.resize(ringRows * m);
    for (size_t r = 0; r < std::min(m, h + 1); ++r) {
        const float *row = g.data() + r * m;
        for (size_t j = 0; j < m; ++j)
            acc[j] += row[j];
    }
    for (size_t i = 0; i < m; ++i) {
        if (i > 0 && i + h < m) {
            const float *add = g.data() + (i + h) * m; // not overwritten yet
            for (size_t j = 0; j < m; ++j)
                acc[j] += add[j];
        }
        float *slot = ring.data() + (i % ringRows) * m;
        if (i > h) {
            // Row i - h - 1 lives in the slot row i is about to take.
            for (size_t j = 0; j < m; ++j)
                acc[j] -= slot[j];
        }
        float *row = g.data() + i * m;
        std::copy(row, row + m, slot);
        const size_t lo = i > h ? i - h : 0, hi = std::min(m, i + h + 1);
        const double inv = 1.0 / static_cast<double>(hi - lo);
        for (size_t j = 0; j < m; ++j)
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
    std::vector<size_t> arg;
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
    double *x = sc.samples.data();
    for (int j = 0; j < m; ++j, x += kDims) {
        const int first = sp.skip + j * sp.step, last = std::min(sp.n, first + sp.step);
        for (int fr = first; fr < last; ++fr)
            for (int k = 0; k < kLimbBoneCount; ++k)
                x[k] += features.angle(fr, k);
        for (int k = 0; k < kLimbBoneCount; ++k)
            x[k] /= (last - first);
    }
    const size_t samples = sc.samples.size() / kDims; // m
    for (size_t j = 0; j < samples; ++j) {
        const size_t jl = j > 0 ? j - 1 : 0, jr = std::min(samples - 1, j + 1);
        const double dt = static_cast<double>(jr - jl) * sp.ts;
        double *x = sc.samples.data() + j * kDims;
        const double *l = sc.samples.data() + jl * kDims;
        const double *r = sc.samples.data() + jr * kDims;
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
void squaredDistances(size_t first, size_t m, bool pairs, Scratch &sc)
{
    sc.gram.resize(m * m);
    sc.pairs.clear();
    if (pairs)
        sc.pairs.reserve(m * (m - 1) / 2);
    const double *base = sc.samples.data() + first * kDims;
    for (size_t i = 0; i < m; ++i) {
        const double *xi = base + i * kDims;
        sc.gram[i * m + i] = 0.0f;
        for (size_t j = i + 1; j < m; ++j) {
            const float v = static_cast<float>(squaredDistance(xi, base + j * kDims));
            sc.gram[i * m + j] = v;
            sc.gram[j * m + i] = v;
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
float takeInverseMedian(size_t m, size_t count, Scratch &sc)
{
    std::vector<size_t> idx(count);
    const double spacing = static_cast<double>(m - 1) / static_cast<double>(count - 1);
    for (size_t k = 0; k < count; ++k)
        idx[k] = static_cast<size_t>(std::nearbyint(static_cast<double>(k) * spacing)); // half to even, as numpy
    sc.pairs.clear();
    sc.pairs.reserve(count * (count - 1) / 2);
    for (size_t a = 0; a < count; ++a) {
        const double *xa = sc.samples.data() + idx[a] * kDims;
        for (size_t b = a + 1; b < count; ++b)
            sc.pairs.push_back(static_cast<float>(squaredDistance(xa, sc.samples.data() + idx[b] * kDims)));
    }
    return inverseMedian(sc);
}

/**
 * Windowed kernel mean embeddings: G = B K B^T with B the box filter of +-h samples.
 * With several scales, G is the mean of B_s K B_s^T over octave-spaced windows: the kernel
 * of the concatenated (scaled) embeddings, so a cut must pay off at every scale on average.
 */
void windowedEmbedding(const Sampling &sp, size_t firstSample, const ChangePointSettings &settings, float invMedian, Scratch &sc)
{
    const size_t m = static_cast<size_t>(sp.m);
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
            const double *base = sc.samples.data() + firstSample * kDims;
            for (size_t i = 0; i < m; ++i) {
                const double *xi = base + i * kDims;
                float *row = sc.work.data() + i * m;
                for (size_t j = 0; j < m; ++j)
                    row[j] = std::exp(-static_cast<float>(squaredDistance(xi, base + j * kDims)) * invMedian);
            }
        }
        if (hk > 0) {
            filterRows(sc.work, m, hk, sc.prefix);
            filterColumns(sc.work, m, hk, sc.acc, sc.ring);
        }
        if (k == 0) {
            sc.gram.swap(sc.work);
            sc.work.resize(m * m);
        } else {
            for (size_t i = 0; i < m * m; ++i)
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
std::vector<int> segment(size_t m, double ts, size_t minLen, double pen, Scratch &sc)
{
    const double inf = std::numeric_limits<double>::infinity();
    sc.s.assign(m + 1, 0.0);
    sc.f.assign(m + 1, inf);
    sc.arg.assign(m + 1, 0);
    sc.diag.assign(m + 1, 0.0);
    sc.rowPrefix.assign(m + 1, 0.0);
    for (size_t i = 0; i < m; ++i)
        sc.diag[i + 1] = sc.diag[i] + sc.gram[i * m + i];
    sc.f[0] = -pen;
    for (size_t b = 1; b <= m; ++b) {
        const float *g = sc.gram.data() + (b - 1) * m; // row b-1 = column b-1
        for (size_t i = 0; i + 1 < b; ++i)
            sc.rowPrefix[i + 1] = sc.rowPrefix[i] + g[i];
        const double total = sc.rowPrefix[b - 1];
        const double gbb = g[b - 1];
        for (size_t a = 0; a < b; ++a)
            sc.s[a] += 2.0 * (total - sc.rowPrefix[a]) + gbb;
        double best = inf;
        size_t bestA = 0;
        for (size_t a = 0; a + minLen <= b; ++a) {
            if (a != 0 && a < minLen)
                continue;
            const double fa = sc.f[a];
            if (fa == inf)
                continue;
            const double cost = ts * ((sc.diag[b] - sc.diag[a]) - sc.s[a] / static_cast<double>(b - a));
            const double v = fa + cost + pen;
            if (v < best) {
                best = v;
                bestA = a;
            }
        }
        sc.f[b] = best;
        sc.arg[b] = bestA;
    }
    // Sample indices back in the int frames the candidates are counted in.
    std::vector<int> bounds{static_cast<int>(m)};
    for (size_t b = m; b > 0;) {
        b = sc.arg[b];
        bounds.push_back(static_cast<int>(b));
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
