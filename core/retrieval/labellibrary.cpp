// SPDX-License-Identifier: GPL-3.0-or-later
#include "labellibrary.h"

#include "cliplabels.h"
#include "exercisesplit.h"
#include "labelevidence.h"
#include "recognitioncuts.h"
#include "subsequencedtw.h"

#include "analysis/bonedirections.h"
#include "analysis/changepointdetector.h"
#include "analysis/featureextractor.h"

#include <Eigen/Core>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>

namespace mocapcut {

namespace {

constexpr int kDims = kBoneDirectionDims; // 24
constexpr int kZDims = 2 * kDims;                    // standardised values + velocities
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kScaleFloor = 0.05;                 // as SequencePreparer::statistics
constexpr double kVelocityFloor = 0.01;

/** Where the samples of a take lie: frames skip + j x step .. + step - 1. */
struct Grid {
    int n = 0;
    int skip = 0;
    int step = 1;
    int m = 0;
};

Grid gridOf(const FeatureSignal &f, const std::vector<float> &directions)
{
    Grid g;
    g.n = std::min<int>(f.frameCount, static_cast<int>(directions.size() / kDims));
    if (g.n < 1 || !(f.frameTime > 0))
        return g;
    g.skip = std::min(leadingReferenceFrames(f), g.n - 1);
    g.step = std::max(1, static_cast<int>(std::lround(1.0 / (LabelLibrary::kRateHz * f.frameTime))));
    g.m = (g.n - g.skip + g.step - 1) / g.step;
    return g;
}

/** 10-Hz block means of the directions (m x 24; the last block may be partial). */
std::vector<double> blockMeans(const std::vector<float> &directions, const Grid &g)
{
    std::vector<double> x(static_cast<size_t>(g.m) * kDims, 0.0);
    double *row = x.data();
    for (int j = 0; j < g.m; ++j, row += kDims) {
        const int a = g.skip + j * g.step, b = std::min(g.n, a + g.step);
        for (int fr = a; fr < b; ++fr) {
            const float *d = directions.data() + static_cast<size_t>(fr) * kDims;
            for (int k = 0; k < kDims; ++k)
                row[k] += d[k];
        }
        for (int k = 0; k < kDims; ++k)
            row[k] /= (b - a);
    }
    return x;
}

/** Library-wide standardisation (as SequencePreparer): z = [(x - mean) s, w v vs]. */
struct Standardiser {
    double mean[kDims] = {};
    double scale[kDims] = {};
    double velScale[kDims] = {};

    std::vector<float> apply(const std::vector<double> &x, int m) const
    {
        const size_t samples = static_cast<size_t>(m);
        std::vector<float> z(samples * kZDims);
        for (size_t j = 0; j < samples; ++j) {
            const size_t jl = j > 0 ? j - 1 : 0, jr = std::min(samples - 1, j + 1);
            const double span = static_cast<double>(jr - jl);
            for (int k = 0; k < kDims; ++k) {
                const double v = span > 0 ? (x[jr * kDims + k] - x[jl * kDims + k]) / span : 0.0;
                z[j * kZDims + k] = static_cast<float>((x[j * kDims + k] - mean[k]) * scale[k]);
                z[j * kZDims + kDims + k] = static_cast<float>(LabelLibrary::kVelocityWeight * v * velScale[k]);
            }
        }
        return z;
    }
};

/** Squared distance between the mean of query window q and each library window's mean. */
struct WindowPrefilter {
    const Eigen::MatrixXf &cross;     ///< query means^T x window means (Q x W)
    const Eigen::RowVectorXf &windowNorms;
    float queryNorm;
    Eigen::Index q;

    // |q - w|^2 = |q|^2 + |w|^2 - 2 q.w
    float squaredDistance(int w) const { return std::max(0.0f, queryNorm + windowNorms(w) - 2.0f * cross(q, w)); }
};

/**
 * Library windows a query of the separation (LabelEvidence::separation) must not be aligned
 * with: the other performers', its own label's, and its own take's within radius samples of
 * it (their stretches overlap the query's own samples). The default excludes nothing.
 */
struct WindowExclusion {
    bool ownOnly = false;
    int label = -1;
    size_t take = std::numeric_limits<size_t>::max();
    int start = 0;
    int radius = 0;
};

struct LibTake {
    int m = 0;
    std::vector<float> z;     ///< m x 48
    std::vector<int> label;   ///< m, -1 = unlabelled
    std::vector<float> boneLengths; ///< who performed it (empty: not known)
};

} // namespace

struct LabelLibrary::Data {
    std::vector<LibTake> takes;
    QStringList vocabulary;
    Standardiser stats;
    // Window index: labelled library windows every kHop samples and their mean z.
    int n = 0;
    std::vector<std::pair<size_t, int>> windows; ///< (take, start)
    std::vector<int> windowLabel;
    Eigen::MatrixXf windowMeans;               ///< 48 x W
    Eigen::RowVectorXf windowNorms;            ///< |window mean|^2, W (the prefilter's)

    void indexWindows();
    // LabelEvidence::separation per set of own takes (a performer): it depends on the library
    // only, and costs more than the proposal of a short take.
    mutable std::mutex separationMutex;
    mutable std::vector<std::pair<std::vector<char>, double>> separations;

    std::vector<char> ownTakes(const std::vector<float> &boneLengths) const;
    std::vector<std::vector<int>> windowsByLabelAndPerformer(const std::vector<char> &ownTake) const;
    double separationOf(const std::vector<char> &ownTake, const std::vector<std::vector<int>> &windowsOf) const;
    void alignQuery(const float *query, int queryLength, const std::vector<std::vector<int>> &windowsOf,
                    const WindowPrefilter &prefilter, float *row, const WindowExclusion &exclude = {}) const;
    double ownSeparation(const std::vector<std::vector<int>> &windowsOf) const;
    bool labelDistances(const LabelSamples &samples, const Grid &g, const std::atomic<bool> *cancel,
                        LabelEvidence &evidence) const;
};

LabelLibrary::LabelLibrary() : d(std::make_unique<Data>()) {}
LabelLibrary::~LabelLibrary() = default;
LabelLibrary::LabelLibrary(LabelLibrary &&) noexcept = default;
LabelLibrary &LabelLibrary::operator=(LabelLibrary &&) noexcept = default;

bool LabelLibrary::isEmpty() const { return d->windows.empty(); }
int LabelLibrary::takeCount() const { return static_cast<int>(d->takes.size()); }
QStringList LabelLibrary::vocabulary() const { return d->vocabulary; }

bool LabelLibrary::samePerformer(const std::vector<float> &a, const std::vector<float> &b)
{
    if (a.empty() || a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!(std::abs(a[i] - b[i]) <= kSamePerformerTolerance * std::max(a[i], b[i])))
            return false;
    return true;
}

namespace {

/** The change points of take at each share of the shipped penalty (one kernel for all). */
std::vector<CandidateList> changePointsAt(const FeatureSignal &take, const std::vector<double> &penaltyRatios)
{
    const ChangePointSettings settings;
    std::vector<double> penalties;
    for (double r : penaltyRatios)
        penalties.push_back(settings.penaltySeconds * r);
    return ChangePointDetector::detectCutsAtPenalties(take, settings, penalties);
}

/** The change points (with their ratios) and, when splits, the split points of samples, from the take. */
void setChangePoints(const FeatureSignal &take, LabelSamples &samples, bool changePoints, bool splits)
{
    const std::vector<CandidateList> points = changePointsAt(take, {1.0, LabelLibrary::kSplitPenaltyRatio});
    if (changePoints) {
        samples.changePoints = candidateFrames(points[0]);
        samples.changePointRatios.clear();
        samples.changePointRatios.reserve(points[0].size());
        for (const Candidate &c : points[0])
            samples.changePointRatios.push_back(c.ratio);
    }
    if (splits) {
        samples.splitPoints = candidateFrames(points[1]);
        samples.hasSplitPoints = true;
    }
}

} // namespace

std::vector<int> LabelLibrary::changePoints(const FeatureSignal &take, double penaltyRatio)
{
    return candidateFrames(changePointsAt(take, {penaltyRatio}).front());
}

void LabelLibrary::completeFromFeatures(const FeatureSignal &take, LabelSamples &samples)
{
    const bool ratios = samples.changePointRatios.size() == samples.changePoints.size();
    if (!samples.hasSplitPoints || !ratios)
        setChangePoints(take, samples, !ratios, !samples.hasSplitPoints);
}

LabelSamples LabelLibrary::samplesOf(const FeatureSignal &take, const std::vector<float> &directions, const std::vector<float> &boneLengths)
{
    LabelSamples out;
    out.boneLengths = boneLengths;
    const Grid g = gridOf(take, directions);
    out.n = g.n;
    out.skip = g.skip;
    out.step = g.step;
    out.m = g.m;
    out.frameTime = take.frameTime;
    if (g.m < 1)
        return out;
    out.means = blockMeans(directions, g);
    setChangePoints(take, out, true, true);
    return out;
}

namespace {

/** A curated take's samples and their labels, before the library-wide standardisation. */
struct RawTake {
    const CuratedTake *source = nullptr;
    Grid grid;
    std::vector<double> x;
    QStringList labels; ///< per sample
    double frameTime = 0.0;
    bool cached = false;
};

/** The usable curated takes (at least one labelled sample each) and the labels they use. */
std::vector<RawTake> rawTakes(const std::vector<CuratedTake> &curated, QStringList &vocabulary)
{
    std::vector<RawTake> raws;
    for (const CuratedTake &t : curated) {
        const bool cached = t.samples && t.samples->means.size() == static_cast<size_t>(t.samples->m) * kDims;
        if ((!cached && (!t.features || !t.directions)) || t.clipLabels.size() != static_cast<qsizetype>(t.cuts.size()) + 1)
            continue;
        RawTake r;
        r.source = &t;
        r.cached = cached;
        if (cached) {
            r.grid = {t.samples->n, t.samples->skip, std::max(1, t.samples->step), t.samples->m};
            r.frameTime = t.samples->frameTime;
        } else {
            r.grid = gridOf(*t.features, *t.directions);
            r.frameTime = t.features->frameTime;
        }
        if (r.grid.m < 2 || !(r.frameTime > 0))
            continue;
        r.x = cached ? t.samples->means : blockMeans(*t.directions, r.grid);
        bool any = false;
        for (int j = 0; j < r.grid.m; ++j) {
            const int frame = std::min(r.grid.n - 1, r.grid.skip + j * r.grid.step + r.grid.step / 2);
            const auto clip = std::upper_bound(t.cuts.begin(), t.cuts.end(), frame) - t.cuts.begin();
            const QString label = t.clipLabels.at(clip).trimmed();
            r.labels << label;
            if (!label.isEmpty()) {
                any = true;
                if (!vocabulary.contains(label))
                    vocabulary << label;
            }
        }
        if (any)
            raws.push_back(std::move(r));
    }
    return raws;
}

/** Step 2's statistics over the labelled samples (and the steps between consecutive ones). */
Standardiser standardiserOver(const std::vector<RawTake> &raws)
{
    double sum[kDims] = {}, sq[kDims] = {}, dsq[kDims] = {};
    long long count = 0, dcount = 0;
    for (const RawTake &r : raws) {
        const double *prev = nullptr;
        const double *x = r.x.data();
        for (int j = 0; j < r.grid.m; ++j, x += kDims) {
            if (r.labels.at(j).isEmpty())
                continue;
            for (int k = 0; k < kDims; ++k) {
                sum[k] += x[k];
                sq[k] += x[k] * x[k];
                if (prev)
                    dsq[k] += (x[k] - prev[k]) * (x[k] - prev[k]);
            }
            ++count;
            if (prev)
                ++dcount;
            prev = x;
        }
    }
    Standardiser stats;
    for (int k = 0; k < kDims; ++k) {
        stats.mean[k] = sum[k] / count;
        const double var = std::max(0.0, sq[k] / count - stats.mean[k] * stats.mean[k]);
        stats.scale[k] = 1.0 / std::max(std::sqrt(var), kScaleFloor);
        stats.velScale[k] = 1.0 / std::max(dcount > 0 ? std::sqrt(dsq[k] / dcount) : 0.0, kVelocityFloor);
    }
    return stats;
}

} // namespace

/** The window index of step 3's fast path: labelled windows of n samples every kHop, and their mean z. */
void LabelLibrary::Data::indexWindows()
{
    n = static_cast<int>(std::lround(kQuerySeconds * kRateHz)) | 1;
    std::vector<Eigen::VectorXf> means;
    size_t k = 0;
    for (const LibTake &t : takes) {
        const int len = std::min(n, t.m);
        const Eigen::Map<const Eigen::MatrixXf> z(t.z.data(), kZDims, t.m); // column j: sample j
        // Column j: the sum of z over samples [0, j).
        Eigen::MatrixXd prefix = Eigen::MatrixXd::Zero(kZDims, t.m + 1);
        for (int j = 0; j < t.m; ++j)
            for (int c = 0; c < kZDims; ++c)
                prefix(c, j + 1) = prefix(c, j) + z(c, j);
        for (int s = 0; s < std::max(1, t.m - n + 1); s += kHop) {
            const int l = t.label[static_cast<size_t>(std::min(t.m - 1, s + n / 2))];
            if (l < 0)
                continue;
            Eigen::VectorXf mean(kZDims);
            for (int c = 0; c < kZDims; ++c)
                mean(c) = static_cast<float>((prefix(c, s + len) - prefix(c, s)) / len);
            windows.emplace_back(k, s);
            windowLabel.push_back(l);
            means.push_back(std::move(mean));
        }
        ++k;
    }
    windowMeans.resize(kZDims, static_cast<Eigen::Index>(means.size()));
    for (size_t w = 0; w < means.size(); ++w)
        windowMeans.col(static_cast<Eigen::Index>(w)) = means[w];
    windowNorms = windowMeans.colwise().squaredNorm();
}

LabelLibrary LabelLibrary::build(const std::vector<CuratedTake> &curated, const std::atomic<bool> *cancel)
{
    LabelLibrary lib;
    Data &d = *lib.d;
    QStringList vocabulary;
    std::vector<RawTake> raws = rawTakes(curated, vocabulary);
    if (raws.empty())
        return lib;
    vocabulary.sort();
    d.vocabulary = vocabulary;
    d.stats = standardiserOver(raws);
    for (RawTake &r : raws) {
        if (cancel && cancel->load())
            return lib; // the caller discards a cancelled build
        LibTake t;
        t.m = r.grid.m;
        t.z = d.stats.apply(r.x, t.m);
        r.x = {}; // a library of a thousand takes: do not hold both copies
        t.boneLengths = r.cached ? r.source->samples->boneLengths : r.source->boneLengths;
        for (int j = 0; j < t.m; ++j)
            t.label.push_back(r.labels.at(j).isEmpty() ? -1 : static_cast<int>(vocabulary.indexOf(r.labels.at(j))));
        d.takes.push_back(std::move(t));
    }
    d.indexWindows();
    return lib;
}

LibraryProposal LabelLibrary::propose(const FeatureSignal &take, const std::vector<float> &directions, const std::vector<float> &boneLengths,
                                      const std::atomic<bool> *cancel) const
{
    return propose(samplesOf(take, directions, boneLengths), cancel);
}

namespace {

/** The sample of a frame on grid g (rounded). */
int sampleOf(const Grid &g, int frame)
{
    return static_cast<int>(std::lround(static_cast<double>(frame - g.skip) / g.step));
}

/** The query windows of step 3: n samples every kHop, their start samples and mean z (48 x Q). */
struct QueryWindows {
    std::vector<int> centres;
    std::vector<int> starts;
    Eigen::MatrixXf means;
};

QueryWindows queryWindows(const std::vector<float> &z, int m, int n)
{
    QueryWindows w;
    for (int c = n / 2; c < std::max(n / 2 + 1, m - n / 2); c += LabelLibrary::kHop)
        w.centres.push_back(c);
    const Eigen::Map<const Eigen::MatrixXf> samples(z.data(), kZDims, m); // column j: sample j
    w.starts.resize(w.centres.size());
    w.means.resize(kZDims, static_cast<Eigen::Index>(w.centres.size()));
    for (size_t q = 0; q < w.centres.size(); ++q) {
        const int s = std::clamp(w.centres[q] - n / 2, 0, m - n);
        w.starts[q] = s;
        for (int c = 0; c < kZDims; ++c) {
            double acc = 0.0;
            for (int i = 0; i < n; ++i)
                acc += samples(c, s + i);
            w.means(c, static_cast<Eigen::Index>(q)) = static_cast<float>(acc / n);
        }
    }
    return w;
}

/**
 * The performer gap of step 3: median over the query windows of the nearest other-performer
 * distance / the nearest own one, at least 1 (1 when either group has no finite distance).
 * nearest holds a column per query window of 2 x labels distances: own labels, then the others'.
 */
double performerGap(const Eigen::MatrixXf &nearest, int labels)
{
    std::vector<double> own, other;
    for (Eigen::Index q = 0; q < nearest.cols(); ++q) {
        const float *r = nearest.col(q).data();
        const float o = *std::min_element(r, r + labels), x = *std::min_element(r + labels, r + 2 * labels);
        if (std::isfinite(o) && std::isfinite(x)) {
            own.push_back(o);
            other.push_back(x);
        }
    }
    if (own.empty() || !(medianOf(own) > 0))
        return 1.0;
    return std::max(1.0, medianOf(other) / medianOf(own));
}

/**
 * Per inner clip edge (a cut, in samples of g), the ratio of the change point at that sample,
 * 0 where the cut is none (a split or recognition cut) or the samples have no ratios.
 */
std::vector<float> ratiosOfCuts(const std::vector<int> &edges, const LabelSamples &samples, const Grid &g)
{
    std::vector<float> out(edges.size() > 2 ? edges.size() - 2 : 0, 0.0f);
    if (samples.changePointRatios.size() != samples.changePoints.size())
        return out;
    for (size_t j = 0; j < samples.changePoints.size(); ++j) {
        const int b = sampleOf(g, samples.changePoints[j]);
        const auto it = std::lower_bound(edges.begin() + 1, edges.end() - 1, b);
        if (it != edges.end() - 1 && *it == b)
            out[static_cast<size_t>(it - edges.begin() - 1)] = samples.changePointRatios[j];
    }
    return out;
}

/** Step 4: the clips between the change points, as sample edges 0 = e0 < e1 < ... < m. */
std::vector<int> clipEdges(const std::vector<int> &changePoints, const Grid &g)
{
    std::vector<int> edges{0};
    for (int c : changePoints) {
        const int b = sampleOf(g, c);
        if (b > edges.back() && b < g.m)
            edges.push_back(b);
    }
    edges.push_back(g.m);
    return edges;
}

/** The split candidates of step 5 (frames) as samples of grid g, sorted. */
std::vector<int> gridSamples(const std::vector<int> &frames, const Grid &g)
{
    std::vector<int> out;
    out.reserve(frames.size());
    for (int f : frames)
        out.push_back(sampleOf(g, f));
    std::sort(out.begin(), out.end());
    return out;
}

/** The change-point detector's minimum clip, in samples: the shortest part a split may leave. */
int minimumClipSamples()
{
    const ChangePointSettings cp;
    return std::max(1, static_cast<int>(std::lround(cp.minSegmentSeconds * LabelLibrary::kRateHz)));
}

} // namespace

/** Per library take: whether it is of the performer with these bone lengths. */
std::vector<char> LabelLibrary::Data::ownTakes(const std::vector<float> &boneLengths) const
{
    std::vector<char> own(takes.size(), 0);
    for (size_t k = 0; k < takes.size(); ++k)
        own[k] = LabelLibrary::samePerformer(takes[k].boneLengths, boneLengths);
    return own;
}

/** Per label (2 x L slots: label l of the take's own performer at 2l, of the others at 2l + 1) the library windows. */
std::vector<std::vector<int>> LabelLibrary::Data::windowsByLabelAndPerformer(const std::vector<char> &ownTake) const
{
    const int L = static_cast<int>(vocabulary.size());
    std::vector<std::vector<int>> out(static_cast<size_t>(2 * L));
    for (size_t w = 0; w < windows.size(); ++w) {
        const int group = ownTake[windows[w].first] ? 0 : 1;
        out[static_cast<size_t>(2 * windowLabel[w] + group)].push_back(static_cast<int>(w));
    }
    return out;
}

/**
 * Step 3 for one query window: per label and performer group, the kTopK library windows
 * nearest by window mean (prefilter) aligned by subsequence
 * DTW against the labelled runs of the stretch around them; row gets the least cost per label
 * (own labels, then the others').
 */
void LabelLibrary::Data::alignQuery(const float *query, int queryLength, const std::vector<std::vector<int>> &windowsOf,
                                    const WindowPrefilter &prefilter, float *row, const WindowExclusion &exclude) const
{
    const int L = static_cast<int>(vocabulary.size());
    thread_local SubsequenceDtw dtw;
    thread_local std::vector<float> cost;
    thread_local std::vector<int> begin;
    thread_local std::vector<std::pair<float, int>> near;
    for (size_t lg = 0; lg < windowsOf.size(); ++lg) {
        const std::vector<int> &ws = windowsOf[lg];
        float *labelRow = row + (lg % 2) * L;
        if (ws.empty() || (exclude.ownOnly && lg % 2 == 1) || static_cast<int>(lg / 2) == exclude.label)
            continue;
        near.clear();
        for (int w : ws) {
            if (exclude.radius > 0) { // only the separation's queries exclude: the proposal's loop stays as lean
                const auto [take, s] = windows[static_cast<size_t>(w)];
                if (take == exclude.take && std::abs(s - exclude.start) < exclude.radius)
                    continue;
            }
            near.emplace_back(prefilter.squaredDistance(w), w);
        }
        if (near.empty())
            continue;
        const int K = std::min<int>(kTopK, static_cast<int>(near.size()));
        std::partial_sort(near.begin(), near.begin() + K, near.end());
        for (auto candidate = near.begin(); candidate != near.begin() + K; ++candidate) {
            const auto [take, s] = windows[static_cast<size_t>(candidate->second)];
            const LibTake &t = takes[take];
            const size_t a = static_cast<size_t>(std::max(0, s - queryLength / 2));
            const size_t b = static_cast<size_t>(std::min(t.m, s + queryLength + queryLength / 2));
            // Labelled runs of the stretch: unlabelled samples never match.
            for (size_t r0 = a; r0 < b;) {
                if (t.label[r0] < 0) {
                    ++r0;
                    continue;
                }
                size_t r1 = r0;
                while (r1 < b && t.label[r1] >= 0)
                    ++r1;
                const size_t len = r1 - r0;
                cost.assign(len, kInf);
                begin.assign(len, -1);
                dtw.align(query, queryLength, t.z.data() + r0 * kZDims, static_cast<int>(len), kZDims, cost.data(), begin.data());
                for (size_t j = 0; j < len; ++j) {
                    const float c = cost[j];
                    if (!std::isfinite(c))
                        continue;
                    const size_t mid = (static_cast<size_t>(std::max(0, begin[j])) + j) / 2;
                    const int lab = t.label[r0 + mid];
                    if (lab >= 0)
                        labelRow[lab] = std::min(labelRow[lab], c);
                }
                r0 = r1;
            }
        }
    }
}

/**
 * LabelEvidence::separation: for up to kSeparationWindows of the own takes' windows that lie
 * wholly in one labelled clip, evenly spread, step 3's distance to the nearest own window of
 * another label, leaving out the windows of the same take within two window lengths (their
 * stretches overlap the query's own samples); the median of those, 0 when there are none.
 * windowsOf: windowsByLabelAndPerformer().
 */
double LabelLibrary::Data::ownSeparation(const std::vector<std::vector<int>> &windowsOf) const
{
    const int L = static_cast<int>(vocabulary.size());
    std::vector<int> whole;
    for (int l = 0; l < L; ++l)
        for (int w : windowsOf[static_cast<size_t>(2 * l)]) {
            const auto [take, s] = windows[static_cast<size_t>(w)];
            const LibTake &t = takes[take];
            if (s + n <= t.m && std::all_of(t.label.begin() + s, t.label.begin() + s + n, [l](int x) { return x == l; }))
                whole.push_back(w);
        }
    if (whole.empty())
        return 0.0;
    std::sort(whole.begin(), whole.end());
    const size_t count = std::min(whole.size(), static_cast<size_t>(kSeparationWindows));
    std::vector<int> queries(count);
    Eigen::MatrixXf queryMeans(kZDims, static_cast<Eigen::Index>(count));
    for (size_t i = 0; i < count; ++i) {
        queries[i] = whole[i * whole.size() / count];
        queryMeans.col(static_cast<Eigen::Index>(i)) = windowMeans.col(queries[i]);
    }
    const Eigen::MatrixXf cross = queryMeans.transpose() * windowMeans;
    const Eigen::VectorXf qn = queryMeans.colwise().squaredNorm().transpose();
    std::vector<double> nearest(count, std::numeric_limits<double>::infinity());
    std::vector<size_t> index(count);
    std::iota(index.begin(), index.end(), size_t(0));
    QtConcurrent::blockingMap(index, [&](size_t i) {
        const auto [take, s] = windows[static_cast<size_t>(queries[i])];
        const int l = windowLabel[static_cast<size_t>(queries[i])];
        thread_local std::vector<float> row;
        row.assign(static_cast<size_t>(2 * L), kInf);
        const Eigen::Index column = static_cast<Eigen::Index>(i);
        alignQuery(takes[take].z.data() + static_cast<size_t>(s) * kZDims, n, windowsOf, WindowPrefilter{cross, windowNorms, qn(column), column},
                   row.data(), WindowExclusion{true, l, take, s, 2 * n});
        row[static_cast<size_t>(l)] = kInf; // a stretch around another label's window may reach a clip of the query's label
        nearest[i] = *std::min_element(row.begin(), row.begin() + L);
    });
    std::vector<double> finite;
    std::copy_if(nearest.begin(), nearest.end(), std::back_inserter(finite), [](double v) { return std::isfinite(v); });
    return medianOf(std::move(finite));
}

/** ownSeparation() for these own takes, computed once per library and performer. */
double LabelLibrary::Data::separationOf(const std::vector<char> &ownTake, const std::vector<std::vector<int>> &windowsOf) const
{
    {
        const std::lock_guard<std::mutex> lock(separationMutex);
        for (const auto &[key, value] : separations)
            if (key == ownTake)
                return value;
    }
    const double value = ownSeparation(windowsOf); // outside the lock: concurrent proposals may both compute it
    const std::lock_guard<std::mutex> lock(separationMutex);
    separations.emplace_back(ownTake, value);
    return value;
}

/**
 * Steps 1-3: the take's samples standardised with the library's statistics, query windows
 * every kHop samples, their distance to every label (own performer's takes and, scaled by the
 * performer gap, the others'), spread to the samples nearest each window's centre, with whether
 * that nearest label came from the performer's own takes (the unknown threshold's reference).
 * False when cancelled.
 */
bool LabelLibrary::Data::labelDistances(const LabelSamples &samples, const Grid &g, const std::atomic<bool> *cancel,
                                        LabelEvidence &evidence) const
{
    bool &anyOwn = evidence.ownPerformer;
    std::vector<char> &ownLabel = evidence.ownLabel;
    const int L = static_cast<int>(vocabulary.size());
    const int m = g.m;
    const std::vector<float> z = stats.apply(samples.means, m);
    const int queryLength = std::min(m, n);
    const QueryWindows qw = queryWindows(z, m, queryLength);
    const int Q = static_cast<int>(qw.centres.size());
    const Eigen::MatrixXf cross = qw.means.transpose() * windowMeans; // one GEMM for every query and window
    const Eigen::VectorXf qn = qw.means.colwise().squaredNorm().transpose();
    const std::vector<char> ownTake = ownTakes(samples.boneLengths);
    anyOwn = std::find(ownTake.begin(), ownTake.end(), 1) != ownTake.end();
    const std::vector<std::vector<int>> windowsOf = windowsByLabelAndPerformer(ownTake);
    ownLabel.assign(windowsOf.size() / 2, 0); // one per label
    for (size_t l = 0; l < ownLabel.size(); ++l)
        ownLabel[l] = !windowsOf[2 * l].empty();
    evidence.separation = anyOwn ? separationOf(ownTake, windowsOf) : 0.0;
    // Per query window (a column): the nearest distance of each label among the own
    // performer's windows, then among the others'.
    Eigen::MatrixXf nearest = Eigen::MatrixXf::Constant(2 * L, Q, kInf);
    const Eigen::Map<const Eigen::MatrixXf> zSamples(z.data(), kZDims, m); // column j: sample j
    std::vector<size_t> queries(qw.starts.size());
    std::iota(queries.begin(), queries.end(), size_t(0));
    QtConcurrent::blockingMap(queries, [&](size_t q) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return;
        const Eigen::Index column = static_cast<Eigen::Index>(q);
        const WindowPrefilter prefilter{cross, windowNorms, qn(column), column};
        alignQuery(zSamples.col(qw.starts[q]).data(), queryLength, windowsOf, prefilter, nearest.col(column).data());
    });
    if (cancel && cancel->load())
        return false;
    // Distances to other performers' takes are larger for every motion; scale them by how
    // much larger they are on this take (median nearest other / median nearest own).
    const double gap = anyOwn ? performerGap(nearest, L) : 1.0;
    Eigen::MatrixXf perQuery(L, Q);
    std::vector<char> ownNearest(qw.centres.size(), 0); // per query window
    for (int q = 0; q < Q; ++q) {
        float own = kInf, other = kInf;
        for (int l = 0; l < L; ++l) {
            const float o = nearest(l, q), x = static_cast<float>(gap) * nearest(L + l, q);
            own = std::min(own, o);
            other = std::min(other, x);
            perQuery(l, q) = std::min(o, x);
        }
        ownNearest[static_cast<size_t>(q)] = std::isfinite(own) && own <= other;
    }
    Eigen::Map<Eigen::MatrixXf> distanceOf(evidence.distance.data(), L, m); // column t: sample t's distance to each label
    evidence.ownNearest.assign(static_cast<size_t>(m), 0);
    auto sampleOwnNearest = evidence.ownNearest.begin();
    for (int t = 0; t < m; ++t, ++sampleOwnNearest) {
        const int q = std::clamp(static_cast<int>(std::lround(static_cast<double>(t - qw.centres.front()) / kHop)), 0, Q - 1);
        distanceOf.col(t) = perQuery.col(q);
        *sampleOwnNearest = ownNearest[static_cast<size_t>(q)];
    }
    return true;
}

LibraryProposal LabelLibrary::propose(const LabelSamples &samples, const std::atomic<bool> *cancel) const
{
    LibraryProposal out;
    const Grid g{samples.n, samples.skip, std::max(1, samples.step), samples.m};
    const int L = static_cast<int>(d->vocabulary.size());
    if (g.m < 1 || samples.means.size() != static_cast<size_t>(g.m) * kDims)
        return out;
    LabelEvidence evidence;
    evidence.m = g.m;
    evidence.labels = L;
    evidence.distance.assign(static_cast<size_t>(g.m) * static_cast<size_t>(std::max(L, 1)), kInf);
    if (!isEmpty() && !d->labelDistances(samples, g, cancel, evidence)) {
        out.cancelled = true;
        return out;
    }
    evidence.castVotes();
    out.threshold = evidence.threshold;
    out.separation = evidence.separation;

    std::vector<int> edges = clipEdges(samples.changePoints, g);
    if (samples.hasSplitPoints && L > 1 && !samples.splitPoints.empty())
        edges = splitWhereTwoExercises(edges, gridSamples(samples.splitPoints, g), evidence, minimumClipSamples());
    if (evidence.ownPerformer && L > 1)
        edges = cutWhereRecognitionChanges(edges, evidence, minimumClipSamples()).edges;
    Eigen::MatrixXd segCost;
    const std::vector<int> labels = viterbiLabels(edges, evidence, segCost);

    // Step 8: cut frames, clips and confidences.
    const size_t clips = edges.size() - 1;
    out.samePerformer = evidence.ownPerformer;
    for (size_t k = 1; k < clips; ++k) {
        const double f = g.skip + static_cast<double>(edges[k]) * g.step;
        out.cuts.push_back(std::clamp(static_cast<int>(std::nearbyint(f)), 1, g.n - 1));
    }
    out.cutRatios = ratiosOfCuts(edges, samples, g);
    std::vector<int> frameEdges{g.skip};
    frameEdges.insert(frameEdges.end(), out.cuts.begin(), out.cuts.end());
    frameEdges.push_back(g.n);
    for (size_t k = 0; k < clips; ++k) {
        ProposedClip c;
        c.first = frameEdges[k];
        c.last = frameEdges[k + 1] - 1;
        const int l = labels[k];
        const int a = edges[k], b = edges[k + 1];
        // A label no sample of the clip has as its own nearest one is only the least bad of the
        // clip's sums (a clip mixing other motions): unknown, never a guess. So is one hardly
        // nearer than the next label (kDistinctRatio).
        const double *cost = segCost.col(static_cast<Eigen::Index>(k)).data();
        if (l < L && evidence.keepsLabel(a, b, l, std::vector<double>(cost, cost + L))) {
            c.label = d->vocabulary.at(l);
            // At least 0.001: 0 means unknown (a clip a few samples of small margin keep labelled
            // would round to it).
            c.confidence = std::max(0.001, std::round(1000.0 * evidence.confidence(a, b, l)) / 1000.0);
        }
        out.clips.push_back(c);
    }
    return out;
}

CandidateList libraryCandidates(const LibraryProposal &proposal)
{
    CandidateList out;
    for (size_t i = 0; i < proposal.cuts.size(); ++i) {
        Candidate c;
        c.frame = proposal.cuts[i];
        c.kind = Candidate::Kind::Score;
        c.score = i + 1 < proposal.clips.size() ? static_cast<float>(proposal.clips[i + 1].confidence) : 0.0f;
        c.ratio = i < proposal.cutRatios.size() ? proposal.cutRatios[i] : 0.0f;
        c.detector = QString::fromLatin1(kLibraryMethodId);
        out.push_back(c);
    }
    return out;
}

} // namespace mocapcut
