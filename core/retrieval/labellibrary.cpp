#include "labellibrary.h"

#include "subsequencedtw.h"

#include "analysis/bonedirections.h"
#include "analysis/changepointdetector.h"
#include "analysis/featureextractor.h"

#include <Eigen/Core>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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
    for (int j = 0; j < g.m; ++j) {
        const int a = g.skip + j * g.step, b = std::min(g.n, a + g.step);
        double *row = x.data() + static_cast<size_t>(j) * kDims;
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

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

/** Library-wide standardisation (as SequencePreparer): z = [(x - mean) s, w v vs]. */
struct Standardiser {
    double mean[kDims] = {};
    double scale[kDims] = {};
    double velScale[kDims] = {};

    std::vector<float> apply(const std::vector<double> &x, int m) const
    {
        std::vector<float> z(static_cast<size_t>(m) * kZDims);
        for (int j = 0; j < m; ++j) {
            const int jl = std::max(0, j - 1), jr = std::min(m - 1, j + 1);
            const double span = jr - jl;
            for (int k = 0; k < kDims; ++k) {
                const double v = span > 0 ? (x[static_cast<size_t>(jr) * kDims + k] - x[static_cast<size_t>(jl) * kDims + k]) / span : 0.0;
                z[static_cast<size_t>(j) * kZDims + k] = static_cast<float>((x[static_cast<size_t>(j) * kDims + k] - mean[k]) * scale[k]);
                z[static_cast<size_t>(j) * kZDims + kDims + k] = static_cast<float>(LabelLibrary::kVelocityWeight * v * velScale[k]);
            }
        }
        return z;
    }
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
    std::vector<std::pair<int, int>> windows; ///< (take, start)
    std::vector<int> windowLabel;
    Eigen::MatrixXf windowMeans;               ///< 48 x W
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
std::vector<std::vector<int>> changePointsAt(const FeatureSignal &take, const std::vector<double> &penaltyRatios)
{
    const ChangePointSettings settings;
    std::vector<double> penalties;
    for (double r : penaltyRatios)
        penalties.push_back(settings.penaltySeconds * r);
    std::vector<std::vector<int>> out;
    for (const CandidateList &list : ChangePointDetector::detectCutsAtPenalties(take, settings, penalties)) {
        std::vector<int> cuts;
        for (const Candidate &c : list)
            cuts.push_back(c.frame);
        out.push_back(std::move(cuts));
    }
    return out;
}

} // namespace

std::vector<int> LabelLibrary::changePoints(const FeatureSignal &take, double penaltyRatio)
{
    return changePointsAt(take, {penaltyRatio}).front();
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
    std::vector<std::vector<int>> points = changePointsAt(take, {1.0, kSplitPenaltyRatio});
    out.changePoints = std::move(points[0]);
    out.splitPoints = std::move(points[1]);
    return out;
}

LabelLibrary LabelLibrary::build(const std::vector<CuratedTake> &curated, const std::atomic<bool> *cancel)
{
    LabelLibrary lib;
    Data &d = *lib.d;
    struct Raw {
        const CuratedTake *source;
        Grid grid;
        std::vector<double> x;
        QStringList labels; ///< per sample
        double frameTime = 0.0;
        std::vector<int> changePoints; ///< from the cached samples; computed below otherwise
        bool cached = false;
    };
    std::vector<Raw> raws;
    QStringList vocabulary;
    for (const CuratedTake &t : curated) {
        const bool cached = t.samples && t.samples->means.size() == static_cast<size_t>(t.samples->m) * kDims;
        if ((!cached && (!t.features || !t.directions)) || t.clipLabels.size() != static_cast<qsizetype>(t.cuts.size()) + 1)
            continue;
        Raw r;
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
    if (raws.empty())
        return lib;
    vocabulary.sort();
    d.vocabulary = vocabulary;

    // [2] statistics over the labelled samples (and the steps between consecutive ones).
    double sum[kDims] = {}, sq[kDims] = {}, dsq[kDims] = {};
    long long count = 0, dcount = 0;
    for (const Raw &r : raws) {
        const double *prev = nullptr;
        for (int j = 0; j < r.grid.m; ++j) {
            if (r.labels.at(j).isEmpty())
                continue;
            const double *x = r.x.data() + static_cast<size_t>(j) * kDims;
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
    for (int k = 0; k < kDims; ++k) {
        d.stats.mean[k] = sum[k] / count;
        const double var = std::max(0.0, sq[k] / count - d.stats.mean[k] * d.stats.mean[k]);
        d.stats.scale[k] = 1.0 / std::max(std::sqrt(var), kScaleFloor);
        d.stats.velScale[k] = 1.0 / std::max(dcount > 0 ? std::sqrt(dsq[k] / dcount) : 0.0, kVelocityFloor);
    }

    for (Raw &r : raws) {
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

    // Window index for the fast path.
    const int n = static_cast<int>(std::lround(kQuerySeconds * kRateHz)) | 1;
    d.n = n;
    std::vector<std::vector<float>> means;
    for (int k = 0; k < static_cast<int>(d.takes.size()); ++k) {
        const LibTake &t = d.takes[static_cast<size_t>(k)];
        const int len = std::min(n, t.m);
        std::vector<double> prefix((static_cast<size_t>(t.m) + 1) * kZDims, 0.0);
        for (int j = 0; j < t.m; ++j)
            for (int c = 0; c < kZDims; ++c)
                prefix[(static_cast<size_t>(j) + 1) * kZDims + c] = prefix[static_cast<size_t>(j) * kZDims + c] + t.z[static_cast<size_t>(j) * kZDims + c];
        for (int s = 0; s < std::max(1, t.m - n + 1); s += kHop) {
            const int l = t.label[static_cast<size_t>(std::min(t.m - 1, s + n / 2))];
            if (l < 0)
                continue;
            std::vector<float> mean(kZDims);
            for (int c = 0; c < kZDims; ++c)
                mean[static_cast<size_t>(c)] = static_cast<float>((prefix[static_cast<size_t>(s + len) * kZDims + c] - prefix[static_cast<size_t>(s) * kZDims + c]) / len);
            d.windows.emplace_back(k, s);
            d.windowLabel.push_back(l);
            means.push_back(std::move(mean));
        }
    }
    d.windowMeans.resize(kZDims, static_cast<Eigen::Index>(means.size()));
    for (size_t w = 0; w < means.size(); ++w)
        for (int c = 0; c < kZDims; ++c)
            d.windowMeans(c, static_cast<Eigen::Index>(w)) = means[w][static_cast<size_t>(c)];

    return lib;
}

LibraryProposal LabelLibrary::propose(const FeatureSignal &take, const std::vector<float> &directions, const std::vector<float> &boneLengths,
                                      const std::atomic<bool> *cancel) const
{
    return propose(samplesOf(take, directions, boneLengths), cancel);
}

LibraryProposal LabelLibrary::propose(const LabelSamples &samples, const std::atomic<bool> *cancel) const
{
    LibraryProposal out;
    const Grid g{samples.n, samples.skip, std::max(1, samples.step), samples.m};
    const std::vector<int> &changePoints = samples.changePoints;
    const int L = static_cast<int>(d->vocabulary.size());
    if (g.m < 1 || samples.means.size() != static_cast<size_t>(g.m) * kDims) {
        return out;
    }
    const int m = g.m;
    std::vector<float> dl(static_cast<size_t>(m) * static_cast<size_t>(std::max(L, 1)), kInf);
    bool anyOwn = false; // the library holds takes of this take's performer
    if (!isEmpty()) {
        // [1] [2] the take's samples, standardised with the library's statistics.
        const std::vector<float> z = d->stats.apply(samples.means, m);
        // [3] fast path: query windows every kHop samples; per label the kTopK library windows
        // nearest by window mean; DTW only against the stretches around them.
        const int n = std::min(m, d->n);
        std::vector<int> centres;
        for (int c = n / 2; c < std::max(n / 2 + 1, m - n / 2); c += kHop)
            centres.push_back(c);
        const int Q = static_cast<int>(centres.size());
        std::vector<int> starts(static_cast<size_t>(Q));
        Eigen::MatrixXf qmeans(kZDims, Q);
        for (int q = 0; q < Q; ++q) {
            const int s = std::clamp(centres[static_cast<size_t>(q)] - n / 2, 0, m - n);
            starts[static_cast<size_t>(q)] = s;
            for (int c = 0; c < kZDims; ++c) {
                double acc = 0.0;
                for (int i = 0; i < n; ++i)
                    acc += z[static_cast<size_t>(s + i) * kZDims + c];
                qmeans(c, q) = static_cast<float>(acc / n);
            }
        }
        const Eigen::Index W = d->windowMeans.cols();
        // |q - w|^2 = |q|^2 + |w|^2 - 2 q.w (one GEMM)
        const Eigen::MatrixXf cross = qmeans.transpose() * d->windowMeans; // Q x W
        const Eigen::RowVectorXf wn = d->windowMeans.colwise().squaredNorm();
        const Eigen::VectorXf qn = qmeans.colwise().squaredNorm().transpose();
        // Windows per label and group: 0 = takes of the take's own performer, 1 = the others.
        std::vector<char> ownTake(d->takes.size(), 0);
        for (size_t k = 0; k < d->takes.size(); ++k)
            anyOwn |= (ownTake[k] = samePerformer(d->takes[k].boneLengths, samples.boneLengths));
        std::vector<std::vector<int>> windowsOfLabel(static_cast<size_t>(2 * L));
        for (Eigen::Index w = 0; w < W; ++w) {
            const int group = ownTake[static_cast<size_t>(d->windows[static_cast<size_t>(w)].first)] ? 0 : 1;
            windowsOfLabel[static_cast<size_t>(2 * d->windowLabel[static_cast<size_t>(w)] + group)].push_back(static_cast<int>(w));
        }
        std::vector<float> dw2(static_cast<size_t>(Q) * static_cast<size_t>(2 * L), kInf);
        std::vector<int> queries(static_cast<size_t>(Q));
        std::iota(queries.begin(), queries.end(), 0);
        auto work = [&](int q) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return;
            thread_local SubsequenceDtw dtw;
            thread_local std::vector<float> cost;
            thread_local std::vector<int> begin;
            const float *query = z.data() + static_cast<size_t>(starts[static_cast<size_t>(q)]) * kZDims;
            float *row2 = dw2.data() + static_cast<size_t>(q) * static_cast<size_t>(2 * L);
            std::vector<std::pair<float, int>> near;
            for (int lg = 0; lg < 2 * L; ++lg) {
                const std::vector<int> &ws = windowsOfLabel[static_cast<size_t>(lg)];
                float *row = row2 + (lg % 2) * L;
                if (ws.empty())
                    continue;
                near.clear();
                for (int w : ws)
                    near.emplace_back(std::max(0.0f, qn(q) + wn(w) - 2.0f * cross(q, w)), w);
                const int K = std::min<int>(kTopK, static_cast<int>(near.size()));
                std::partial_sort(near.begin(), near.begin() + K, near.end());
                for (int k = 0; k < K; ++k) {
                    const auto [take, s] = d->windows[static_cast<size_t>(near[static_cast<size_t>(k)].second)];
                    const LibTake &t = d->takes[static_cast<size_t>(take)];
                    const int a = std::max(0, s - n / 2), b = std::min(t.m, s + n + n / 2);
                    // Labelled runs of the stretch: unlabelled samples never match.
                    for (int r0 = a; r0 < b;) {
                        if (t.label[static_cast<size_t>(r0)] < 0) {
                            ++r0;
                            continue;
                        }
                        int r1 = r0;
                        while (r1 < b && t.label[static_cast<size_t>(r1)] >= 0)
                            ++r1;
                        const int len = r1 - r0;
                        cost.assign(static_cast<size_t>(len), kInf);
                        begin.assign(static_cast<size_t>(len), -1);
                        dtw.align(query, n, t.z.data() + static_cast<size_t>(r0) * kZDims, len, kZDims, cost.data(), begin.data());
                        for (int j = 0; j < len; ++j) {
                            const float c = cost[static_cast<size_t>(j)];
                            if (!std::isfinite(c))
                                continue;
                            const int mid = (std::max(0, begin[static_cast<size_t>(j)]) + j) / 2;
                            const int lab = t.label[static_cast<size_t>(r0 + mid)];
                            if (lab >= 0)
                                row[lab] = std::min(row[lab], c);
                        }
                        r0 = r1;
                    }
                }
            }
        };
        QtConcurrent::blockingMap(queries, work);
        if (cancel && cancel->load()) {
            out.cancelled = true;
            return out;
        }
        // Distances to other performers' takes are larger for every motion; scale them by how
        // much larger they are on this take (median nearest other / median nearest own).
        double gap = 1.0;
        if (anyOwn) {
            std::vector<double> own, other;
            for (int q = 0; q < Q; ++q) {
                const float *r = dw2.data() + static_cast<size_t>(q) * static_cast<size_t>(2 * L);
                const float o = *std::min_element(r, r + L), x = *std::min_element(r + L, r + 2 * L);
                if (std::isfinite(o) && std::isfinite(x)) {
                    own.push_back(o);
                    other.push_back(x);
                }
            }
            if (!own.empty() && median(own) > 0)
                gap = std::max(1.0, median(other) / median(own));
        }
        std::vector<float> dw(static_cast<size_t>(Q) * static_cast<size_t>(L), kInf);
        for (int q = 0; q < Q; ++q)
            for (int l = 0; l < L; ++l) {
                const float *r = dw2.data() + static_cast<size_t>(q) * static_cast<size_t>(2 * L);
                dw[static_cast<size_t>(q) * L + l] = std::min(r[l], static_cast<float>(gap) * r[L + l]);
            }
        for (int t = 0; t < m; ++t) {
            const int q = std::clamp(static_cast<int>(std::lround(static_cast<double>(t - centres.front()) / kHop)), 0, Q - 1);
            std::copy_n(dw.data() + static_cast<size_t>(q) * static_cast<size_t>(L), L, dl.data() + static_cast<size_t>(t) * static_cast<size_t>(L));
        }
    }

    // [6] threshold and votes.
    std::vector<double> bestFinite;
    std::vector<int> vote(static_cast<size_t>(m), -1);
    std::vector<float> best(static_cast<size_t>(m), kInf);
    for (int t = 0; t < m; ++t) {
        const float *row = dl.data() + static_cast<size_t>(t) * static_cast<size_t>(L);
        for (int l = 0; l < L; ++l)
            if (row[l] < best[static_cast<size_t>(t)]) {
                best[static_cast<size_t>(t)] = row[l];
                vote[static_cast<size_t>(t)] = l;
            }
        if (std::isfinite(best[static_cast<size_t>(t)]))
            bestFinite.push_back(best[static_cast<size_t>(t)]);
    }
    const double threshold = bestFinite.empty() ? 0.0 : kAcceptFactor * median(bestFinite);
    for (int t = 0; t < m; ++t)
        if (!(best[static_cast<size_t>(t)] <= threshold))
            vote[static_cast<size_t>(t)] = -1;
    out.threshold = threshold;

    // Segments between the change points.
    auto toSample = [&](int frame) { return static_cast<int>(std::lround(static_cast<double>(frame - g.skip) / g.step)); };
    std::vector<int> edges{0};
    for (int c : changePoints) {
        const int b = toSample(c);
        if (b > edges.back() && b < m)
            edges.push_back(b);
    }
    edges.push_back(m);

    // A clip of samples [a, b) keeps known label l when a window of it votes for l and its
    // summed distance to l is at most kDistinctRatio x its distance to every other label.
    auto sums = [&](int a, int b, std::vector<double> &s) {
        s.assign(static_cast<size_t>(L), 0.0);
        for (int t = a; t < b; ++t)
            for (int l = 0; l < L; ++l)
                s[static_cast<size_t>(l)] += std::min(static_cast<double>(dl[static_cast<size_t>(t) * static_cast<size_t>(L) + static_cast<size_t>(l)]), 1e6);
    };
    auto keepsLabel = [&](int a, int b, int l, const std::vector<double> &s) {
        if (l < 0 || l >= L || std::none_of(vote.begin() + a, vote.begin() + b, [l](int v) { return v == l; }))
            return false;
        double other = std::numeric_limits<double>::infinity();
        for (int j = 0; j < L; ++j)
            if (j != l)
                other = std::min(other, s[static_cast<size_t>(j)]);
        return !(s[static_cast<size_t>(l)] > kDistinctRatio * other);
    };

    // [5] Split a clip at the split candidates at least a minimum clip from its ends: each
    // piece takes its nearest label, equal neighbours join; where that label changes the clip
    // is cut if every part keeps its label by the rule above.
    if (samples.hasSplitPoints && L > 1 && !samples.splitPoints.empty()) {
        const ChangePointSettings cp;
        const int minClip = std::max(1, static_cast<int>(std::lround(cp.minSegmentSeconds * kRateHz)));
        std::vector<int> splits;
        for (int c : samples.splitPoints)
            splits.push_back(toSample(c));
        std::sort(splits.begin(), splits.end());
        std::vector<int> split{0};
        std::vector<double> s;
        for (size_t k = 0; k + 1 < edges.size(); ++k) {
            const int a = edges[k], b = edges[k + 1];
            std::vector<int> pieces{a};
            for (int w : splits)
                if (w >= a + minClip && w <= b - minClip && w > pieces.back())
                    pieces.push_back(w);
            pieces.push_back(b);
            std::vector<int> partEdges{a}, partLabels;
            for (size_t p = 0; p + 1 < pieces.size(); ++p) {
                sums(pieces[p], pieces[p + 1], s);
                const int l = static_cast<int>(std::min_element(s.begin(), s.end()) - s.begin());
                if (!partLabels.empty() && partLabels.back() == l)
                    continue;
                if (!partLabels.empty())
                    partEdges.push_back(pieces[p]);
                partLabels.push_back(l);
            }
            partEdges.push_back(b);
            bool all = partLabels.size() > 1;
            for (size_t p = 0; all && p < partLabels.size(); ++p) {
                sums(partEdges[p], partEdges[p + 1], s);
                all = keepsLabel(partEdges[p], partEdges[p + 1], partLabels[p], s);
            }
            if (all)
                split.insert(split.end(), partEdges.begin() + 1, partEdges.end() - 1);
            split.push_back(b);
        }
        edges = std::move(split);
    }
    const int S = static_cast<int>(edges.size()) - 1;

    // Viterbi over the segments: L labels + unknown (state L); neighbours never share a known label.
    const int states = L + 1;
    std::vector<double> segCost(static_cast<size_t>(S) * static_cast<size_t>(states));
    for (int k = 0; k < S; ++k) {
        double *c = segCost.data() + static_cast<size_t>(k) * static_cast<size_t>(states);
        for (int l = 0; l < L; ++l) {
            double sum = 0.0;
            for (int t = edges[static_cast<size_t>(k)]; t < edges[static_cast<size_t>(k) + 1]; ++t)
                sum += std::min(static_cast<double>(dl[static_cast<size_t>(t) * static_cast<size_t>(L) + static_cast<size_t>(l)]), 1e6);
            c[l] = sum;
        }
        c[L] = threshold * (edges[static_cast<size_t>(k) + 1] - edges[static_cast<size_t>(k)]);
    }
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> F(segCost.begin(), segCost.begin() + states);
    std::vector<std::vector<int>> back;
    for (int k = 1; k < S; ++k) {
        std::vector<int> arg(static_cast<size_t>(states), 0);
        std::vector<double> next(static_cast<size_t>(states));
        for (int j = 0; j < states; ++j) {
            double bestV = inf;
            int bestI = 0;
            for (int i = 0; i < states; ++i) {
                const double v = F[static_cast<size_t>(i)] + ((i == j && j < L) ? inf : 0.0);
                if (v < bestV) {
                    bestV = v;
                    bestI = i;
                }
            }
            arg[static_cast<size_t>(j)] = bestI;
            next[static_cast<size_t>(j)] = bestV + segCost[static_cast<size_t>(k) * static_cast<size_t>(states) + static_cast<size_t>(j)];
        }
        F = std::move(next);
        back.push_back(std::move(arg));
    }
    std::vector<int> labels{static_cast<int>(std::min_element(F.begin(), F.end()) - F.begin())};
    for (auto it = back.rbegin(); it != back.rend(); ++it)
        labels.push_back((*it)[static_cast<size_t>(labels.back())]);
    std::reverse(labels.begin(), labels.end());

    // [7] cut frames, clips and confidences.
    out.samePerformer = anyOwn;
    for (int k = 1; k < S; ++k) {
        const double f = g.skip + static_cast<double>(edges[static_cast<size_t>(k)]) * g.step;
        out.cuts.push_back(std::clamp(static_cast<int>(std::nearbyint(f)), 1, g.n - 1));
    }
    std::vector<int> fe{g.skip};
    fe.insert(fe.end(), out.cuts.begin(), out.cuts.end());
    fe.push_back(g.n);
    for (int k = 0; k < S; ++k) {
        ProposedClip c;
        c.first = fe[static_cast<size_t>(k)];
        c.last = fe[static_cast<size_t>(k) + 1] - 1;
        const int l = labels[static_cast<size_t>(k)];
        if (l < L) {
            int agree = 0;
            const int a = edges[static_cast<size_t>(k)], b = edges[static_cast<size_t>(k) + 1];
            for (int t = a; t < b; ++t)
                agree += vote[static_cast<size_t>(t)] == l;
            // A label no window of the clip has as its own nearest one is only the least bad
            // of the clip's sums (a clip mixing other motions): unknown, never a guess. So is
            // one hardly nearer than the next label (kDistinctRatio).
            const double *cost = segCost.data() + static_cast<size_t>(k) * static_cast<size_t>(states);
            if (keepsLabel(a, b, l, std::vector<double>(cost, cost + L))) {
                c.label = d->vocabulary.at(l);
                c.confidence = std::round(1000.0 * agree / std::max(1, b - a)) / 1000.0;
            }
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
        c.detector = QStringLiteral("library");
        out.push_back(c);
    }
    return out;
}

} // namespace mocapcut
