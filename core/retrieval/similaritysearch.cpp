// SPDX-License-Identifier: GPL-3.0-or-later
#include "similaritysearch.h"

#include "queryenvelope.h"
#include "subsequencedtw.h"

#include <QCoreApplication>
#include <QMutex>
#include <QMutexLocker>
#include <QtConcurrent/QtConcurrentMap>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mocapcut {
namespace {

constexpr float kInf = BandedDtw::kInfinity;

bool overlapsTooMuch(int aFirst, int aLast, int bFirst, int bLast, double maxOverlap)
{
    const int overlap = std::min(aLast, bLast) - std::max(aFirst, bFirst) + 1;
    if (overlap <= 0)
        return false;
    const int shorter = std::min(aLast - aFirst + 1, bLast - bFirst + 1);
    return overlap > maxOverlap * shorter;
}

/**
 * The best non-overlapping matches of one take, kept incrementally: a new match that
 * overlaps a better one is dropped, otherwise it replaces the worse ones it overlaps.
 */
class TakeBest {
public:
    TakeBest(int k, double maxOverlap) : mK(std::max(1, k)), mMaxOverlap(maxOverlap) { mItems.reserve(static_cast<size_t>(mK) + 1); }

    float threshold() const { return static_cast<int>(mItems.size()) >= mK ? mItems.back().distance : kInf; }

    void offer(const SimilarityMatch &m)
    {
        for (const SimilarityMatch &a : mItems)
            if (a.distance <= m.distance && overlapsTooMuch(a.first, a.last, m.first, m.last, mMaxOverlap))
                return;
        mItems.erase(std::remove_if(mItems.begin(), mItems.end(),
                                    [&](const SimilarityMatch &a) {
                                        return overlapsTooMuch(a.first, a.last, m.first, m.last, mMaxOverlap);
                                    }),
                     mItems.end());
        mItems.insert(std::upper_bound(mItems.begin(), mItems.end(), m), m);
        if (static_cast<int>(mItems.size()) > mK)
            mItems.pop_back();
    }

    const std::vector<SimilarityMatch> &items() const { return mItems; }

private:
    int mK;
    double mMaxOverlap;
    std::vector<SimilarityMatch> mItems;
};

/** Window lengths (samples) and the query's envelope for each. */
struct PreparedQuery {
    const float *samples = nullptr;
    int n = 0;
    int dims = 0;
    std::vector<QueryEnvelope> envelopes;  ///< one per window length, ascending
    int minLength = 0;
    int maxLength = 0;
};

PreparedQuery prepareQuery(const std::vector<float> &query, int dims, const SearchOptions &options)
{
    PreparedQuery pq;
    pq.samples = query.data();
    pq.dims = dims;
    pq.n = dims > 0 ? static_cast<int>(query.size()) / dims : 0;
    std::vector<int> lengths;
    const int steps = std::max(1, options.lengthSteps);
    for (int k = 0; k < steps; ++k) {
        const double f = steps == 1 ? 1.0
                                    : options.minLengthFactor + (options.maxLengthFactor - options.minLengthFactor) * k / (steps - 1);
        lengths.push_back(std::max(2, static_cast<int>(std::lround(pq.n * f))));
    }
    std::sort(lengths.begin(), lengths.end());
    lengths.erase(std::unique(lengths.begin(), lengths.end()), lengths.end());
    for (int m : lengths)
        pq.envelopes.emplace_back(pq.samples, dims, DtwBand::make(pq.n, m, options.bandFraction));
    pq.minLength = lengths.front();
    pq.maxLength = lengths.back();
    return pq;
}

/** Samples [a, b) lying wholly inside frames [first, last]. */
void sampleRange(const FeatureSequence &seq, int first, int last, int &a, int &b)
{
    const int step = std::max(1, seq.step);
    a = std::clamp((first - seq.firstFrame + step - 1) / step, 0, seq.length);
    if (first < seq.firstFrame)
        a = 0;
    b = std::clamp((last + 1 - seq.firstFrame) / step, 0, seq.length);
    if (last >= seq.frameCount - 1)
        b = seq.length;  // the trailing partial sample belongs to the last clip
}


/** A match in samples of one take: [first, last] inclusive. */
struct SampleMatch {
    int first = 0;
    int last = -1;
    float cost = 0.0f;
    int cycles = 0;
};

bool samplesOverlapTooMuch(const SampleMatch &a, int first, int last, double maxOverlap)
{
    return overlapsTooMuch(a.first, a.last, first, last, maxOverlap);
}

/**
 * The subsequence search of one take: one alignment pass per region, then the best
 * non-overlapping matches, grown into runs of the period for a cyclic query.
 * threshold() is the library-wide K-th best so far (a seed above it cannot enter the list).
 */
template<typename Threshold>
std::vector<SampleMatch> searchSubsequence(const FeatureSequence &seq, const std::vector<std::pair<int, int>> &regions,
                                           const float *query, int n, bool cyclic, const SearchOptions &options, int topK,
                                           const Threshold &threshold, const std::atomic<bool> *cancel, SubsequenceDtw &dtw)
{
    // Per sample of the take: the best alignment ending there, where it starts, its region.
    // Eigen vectors, indexed by the sample numbers themselves.
    Eigen::VectorXf cost = Eigen::VectorXf::Constant(seq.length, kInf);
    Eigen::VectorXi start = Eigen::VectorXi::Constant(seq.length, -1);
    Eigen::VectorXi region = Eigen::VectorXi::Constant(seq.length, -1);
    const int minMatch = (n + 1) / 2;
    for (size_t r = 0; r < regions.size(); ++r) {
        const auto [a, b] = regions[r];
        if (b - a < minMatch)
            continue;
        if (cancel && cancel->load(std::memory_order_relaxed))
            return {};
        dtw.align(query, n, seq.sample(a), b - a, seq.dims, cost.data() + a, start.data() + a, threshold(), cancel);
        for (int j = a; j < b; ++j) {
            region[j] = static_cast<int>(r);
            if (start[j] >= 0)
                start[j] += a;
        }
    }
    std::vector<int> ends;
    ends.reserve(static_cast<size_t>(cost.size()));
    for (int j = 0; j < seq.length; ++j)
        if (cost[j] < kInf)
            ends.push_back(j);
    std::sort(ends.begin(), ends.end(), [&](int x, int y) { return cost[x] < cost[y]; });

    std::vector<SampleMatch> picked;
    auto free = [&](int first, int last) {
        for (const SampleMatch &m : picked)
            if (samplesOverlapTooMuch(m, first, last, options.maxOverlap))
                return false;
        return true;
    };
    // A cyclic seed's run can only get worse than the seed, so a few more seeds than K
    // are taken before the runs are ranked.
    const int seeds = cyclic ? 2 * topK : topK;
    const int tol = std::max(1, n / 4);
    for (int e : ends) {
        if (static_cast<int>(picked.size()) >= seeds)
            break;
        const float c = cost[e];
        if (c > threshold())
            break;
        SampleMatch m{start[e], e, c, cyclic ? 1 : 0};
        if (!free(m.first, m.last))
            continue;
        if (cyclic) {
            const int r = region[e];
            const float limit = options.runExtendRatio * c;
            double sum = c;
            // Forward: the next period starts right after this one ends (within a quarter period).
            for (;;) {
                int best = -1;
                const int hi = std::min(seq.length - 1, m.last + 2 * n + tol);
                for (int j = m.last + minMatch; j <= hi; ++j) {
                    if (region[j] != r || std::abs(start[j] - (m.last + 1)) > tol)
                        continue;
                    if (best < 0 || cost[j] < cost[best])
                        best = j;
                }
                if (best < 0 || cost[best] > limit || !free(m.last + 1, best))
                    break;
                sum += cost[best];
                m.last = best;
                ++m.cycles;
            }
            // Backward: the previous period ends right before this one starts.
            for (;;) {
                int best = -1;
                for (int j = std::max(0, m.first - 1 - tol); j <= std::min(seq.length - 1, m.first - 1 + tol); ++j) {
                    if (region[j] != r || cost[j] == kInf || start[j] > m.first - minMatch)
                        continue;
                    if (best < 0 || cost[j] < cost[best])
                        best = j;
                }
                if (best < 0 || cost[best] > limit || !free(start[best], m.first - 1))
                    break;
                sum += cost[best];
                m.first = start[best];
                ++m.cycles;
            }
            m.cost = static_cast<float>(sum / m.cycles);
        }
        picked.push_back(m);
    }
    std::sort(picked.begin(), picked.end(), [](const SampleMatch &x, const SampleMatch &y) { return x.cost < y.cost; });
    if (static_cast<int>(picked.size()) > topK)
        picked.resize(static_cast<size_t>(topK));
    return picked;
}

/** regions minus the samples that touch frames [first, last]. */
std::vector<std::pair<int, int>> withoutFrames(const FeatureSequence &seq, const std::vector<std::pair<int, int>> &regions,
                                               int first, int last)
{
    int qa = seq.length, qb = -1;  // samples [qa, qb] touch the frames
    for (int s = 0; s < seq.length; ++s)
        if (seq.lastFrameOfSample(s) >= first && seq.frameOfSample(s) <= last) {
            qa = std::min(qa, s);
            qb = std::max(qb, s);
        }
    if (qb < qa)
        return regions;
    std::vector<std::pair<int, int>> out;
    for (const auto &[a, b] : regions) {
        if (a < qa)
            out.emplace_back(a, std::min(b, qa));
        if (b > qb + 1)
            out.emplace_back(std::max(a, qb + 1), b);
    }
    return out;
}

} // namespace

CyclePeriod SimilaritySearch::queryPeriod(const std::vector<float> &query, const SearchOptions &options) const
{
    const int dims = mLibrary.dims();
    if (dims == 0 || query.size() % static_cast<size_t>(dims) != 0)
        return {};
    const int n = static_cast<int>(query.size()) / dims;
    const int minLag = static_cast<int>(std::lround(options.minPeriodSeconds * mLibrary.preparer().options().sampleRate));
    return detectPeriod(query.data(), n, dims, std::min(dims, static_cast<int>(kLimbBoneCount)), minLag, n / 2);
}

std::vector<float> SimilaritySearch::querySequence(const SimilarityQuery &query, QString *error) const
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return std::vector<float>{};
    };
    if (query.take < 0 || query.take >= mLibrary.takeCount())
        return fail(QCoreApplication::translate("Similarity", "There is no take %1.").arg(query.take + 1));
    const FeatureSequence seq = mLibrary.sequence(query.take);
    if (seq.length == 0)
        return fail(QCoreApplication::translate("Similarity", "Take %1 has no bone-angle features.").arg(mLibrary.take(query.take).name));
    if (query.first < 0 || query.last < query.first || query.last >= seq.frameCount)
        return fail(QCoreApplication::translate("Similarity", "Frames %1-%2 are not inside the take (0-%3).")
                        .arg(query.first).arg(query.last).arg(seq.frameCount - 1));
    std::vector<float> out;
    for (int s = 0; s < seq.length; ++s) {
        const int centre = seq.frameOfSample(s) + (seq.step - 1) / 2;
        if (centre >= query.first && centre <= query.last)
            out.insert(out.end(), seq.sample(s), seq.sample(s) + seq.dims);
    }
    if (static_cast<int>(out.size()) < 2 * seq.dims)
        return fail(QCoreApplication::translate("Similarity", "The range is too short to search for: select at least %1 frames.")
                        .arg(2 * seq.step));
    return out;
}

std::vector<SimilarityMatch> SimilaritySearch::run(const SimilarityQuery &query, const SearchOptions &options,
                                                   const ResultCallback &onTake, const std::atomic<bool> *cancel,
                                                   QString *error) const
{
    const std::vector<float> q = querySequence(query, error);
    if (q.empty())
        return {};
    return runSequence(q, query.take, query.first, query.last, options, onTake, cancel);
}

namespace {

/** What every take's search shares: the prepared query and the best distance found so far in any take. */
struct SearchShared {
    explicit SearchShared(const SearchOptions &o) : options(o) {}

    const SearchOptions &options;
    int dims = 0;
    int topK = 1;
    bool subsequence = true;
    PreparedQuery pq;            ///< windows method
    const float *subQuery = nullptr; ///< subsequence method: the query, or one period of it
    int subN = 0;
    bool cyclic = false;
    int queryTake = -1;
    int queryFirst = 0;
    int queryLast = -1;
    std::atomic<float> globalThreshold{kInf};
    const std::atomic<bool> *cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

/** The search of one take of the library, on a worker thread. */
class TakeSearch {
public:
    /** seq: the take's normalised sequence. */
    TakeSearch(SearchShared &shared, const LibraryTake &take, const FeatureSequence &seq, int takeIndex)
        : mShared(shared), mOptions(shared.options), mTake(take), mSeq(seq), mTakeIndex(takeIndex)
        , mBest(shared.topK, shared.options.maxOverlap)
        , mQueryHere(shared.options.excludeQuery && takeIndex == shared.queryTake)
    {
    }

    const TakeBest &run()
    {
        if (mSeq.length == 0 || mSeq.dims != mShared.dims || mShared.cancelled())
            return mBest;
        const std::vector<std::pair<int, int>> regions = searchRegions();
        if (mShared.subsequence) {
            subsequences(regions);
        } else {
            BandedDtw dtw;
            dtw.reserve(std::max(mShared.pq.maxLength, mSeq.length));
            windows(regions, dtw);
            // Whole clips of a comparable length: the natural unit for labelling.
            if (mOptions.includeClips && !mShared.cancelled() && mTake.cuts.clipCount() > 1)
                wholeClips(dtw);
        }
        return mBest;
    }

private:
    float threshold() const { return std::min(mBest.threshold(), mShared.globalThreshold.load(std::memory_order_relaxed)); }

    bool excluded(int f0, int f1) const
    {
        return mQueryHere && overlapsTooMuch(f0, f1, mShared.queryFirst, mShared.queryLast, 0.0);
    }

    SimilarityMatch makeMatch(int f0, int f1, float distance, bool wholeClip) const
    {
        SimilarityMatch m;
        m.take = mTakeIndex;
        m.first = f0;
        m.last = f1;
        m.distance = distance;
        m.wholeClip = wholeClip;
        m.clip = mTake.cuts.clipAt((f0 + f1) / 2);
        if (m.clip >= 0) {
            const int cf = mTake.cuts.clipFirst(m.clip), cl = mTake.cuts.clipLast(m.clip);
            const int ov = std::min(cl, f1) - std::max(cf, f0) + 1;
            m.clipCoverage = static_cast<float>(std::max(0, ov)) / static_cast<float>(cl - cf + 1);
        }
        return m;
    }

    /** Sample ranges the search may use: the whole take, or the clips the filter accepts. */
    std::vector<std::pair<int, int>> searchRegions() const
    {
        std::vector<std::pair<int, int>> regions;
        if (!mOptions.clipFilter) {
            regions.emplace_back(0, mSeq.length);
            return regions;
        }
        for (int c = 0; c < mTake.cuts.clipCount(); ++c) {
            if (!mOptions.clipFilter(mTakeIndex, c))
                continue;
            int a, b;
            sampleRange(mSeq, mTake.cuts.clipFirst(c), mTake.cuts.clipLast(c), a, b);
            if (b > a)
                regions.emplace_back(a, b);
        }
        return regions;
    }

    void subsequences(const std::vector<std::pair<int, int>> &regions)
    {
        SubsequenceDtw subDtw;
        const auto limit = [this] { return threshold(); };
        const std::vector<std::pair<int, int>> searched =
            mQueryHere ? withoutFrames(mSeq, regions, mShared.queryFirst, mShared.queryLast) : regions;
        for (const SampleMatch &sm : searchSubsequence(mSeq, searched, mShared.subQuery, mShared.subN, mShared.cyclic, mOptions,
                                                       mShared.topK, limit, mShared.cancel, subDtw)) {
            SimilarityMatch m = makeMatch(mSeq.frameOfSample(sm.first), mSeq.lastFrameOfSample(sm.last), sm.cost, false);
            m.cycles = sm.cycles;
            mBest.offer(m);
        }
    }

    /** Windows of the query's lengths every hop samples, pruned by LB_Keogh before the banded DTW. */
    void windows(const std::vector<std::pair<int, int>> &regions, BandedDtw &dtw)
    {
        const PreparedQuery &pq = mShared.pq;
        const int hop = std::max(1, static_cast<int>(std::lround(pq.n * mOptions.hopFraction)));
        for (const auto &[a, b] : regions) {
            for (int s = a; s + pq.minLength <= b; s += hop) {
                if (mShared.cancelled())
                    return;
                const float *cand = mSeq.sample(s);
                for (const QueryEnvelope &env : pq.envelopes) {
                    const int m = env.band().m;
                    if (s + m > b)
                        break;
                    const int f0 = mSeq.frameOfSample(s), f1 = mSeq.lastFrameOfSample(s + m - 1);
                    if (excluded(f0, f1))
                        continue;
                    const float thr = threshold();
                    const float thrCost = thr == kInf ? kInf : thr * static_cast<float>(pq.n + m);
                    if (env.lowerBound(cand, thrCost) > thrCost)
                        continue;
                    const float c = dtw.cost(pq.samples, cand, mShared.dims, env.band(), thrCost);
                    if (!(c <= thrCost))
                        continue;
                    mBest.offer(makeMatch(f0, f1, c / static_cast<float>(pq.n + m), false));
                }
            }
        }
    }

    void wholeClips(BandedDtw &dtw)
    {
        const PreparedQuery &pq = mShared.pq;
        for (int c = 0; c < mTake.cuts.clipCount(); ++c) {
            if (mOptions.clipFilter && !mOptions.clipFilter(mTakeIndex, c))
                continue;
            const int cf = mTake.cuts.clipFirst(c), cl = mTake.cuts.clipLast(c);
            int a, b;
            sampleRange(mSeq, cf, cl, a, b);
            const int m = b - a;
            if (m < pq.minLength || m > pq.maxLength || excluded(cf, cl))
                continue;
            const float thr = threshold();
            const float thrCost = thr == kInf ? kInf : thr * static_cast<float>(pq.n + m);
            const float cost = dtw.cost(pq.samples, mSeq.sample(a), mShared.dims, DtwBand::make(pq.n, m, mOptions.bandFraction), thrCost);
            if (cost <= thrCost) {
                SimilarityMatch match = makeMatch(cf, cl, cost / static_cast<float>(pq.n + m), true);
                match.clip = c;
                match.clipCoverage = 1.0f;
                mBest.offer(match);
            }
        }
    }

    SearchShared &mShared;
    const SearchOptions &mOptions;
    const LibraryTake &mTake;
    const FeatureSequence &mSeq;
    const int mTakeIndex;
    TakeBest mBest;
    const bool mQueryHere;
};

} // namespace

std::vector<SimilarityMatch> SimilaritySearch::runSequence(const std::vector<float> &query, int queryTake, int queryFirst,
                                                           int queryLast, const SearchOptions &options,
                                                           const ResultCallback &onTake,
                                                           const std::atomic<bool> *cancel) const
{
    const int dims = mLibrary.dims();
    if (dims == 0 || query.size() < static_cast<size_t>(2 * dims) || query.size() % static_cast<size_t>(dims) != 0)
        return {};
    SearchShared shared(options);
    shared.dims = dims;
    shared.topK = std::max(1, options.topK);
    shared.subsequence = options.method == SearchMethod::Subsequence;
    if (!shared.subsequence)
        shared.pq = prepareQuery(query, dims, options);
    shared.queryTake = queryTake;
    shared.queryFirst = queryFirst;
    shared.queryLast = queryLast;
    shared.cancel = cancel;
    // Subsequence: the whole query, or one period from its middle when it repeats.
    shared.subQuery = query.data();
    shared.subN = static_cast<int>(query.size()) / dims;
    if (shared.subsequence && options.cyclic) {
        const CyclePeriod period = queryPeriod(query, options);
        if (period.isCyclic(options.minPeriodicity, options.minPeriodContrast)) {
            shared.cyclic = true;
            shared.subQuery += std::ptrdiff_t{(shared.subN - period.period) / 2} * dims;
            shared.subN = period.period;
        }
    }

    std::vector<int> takes = options.takes;
    if (takes.empty()) {
        takes.resize(static_cast<size_t>(mLibrary.takeCount()));
        std::iota(takes.begin(), takes.end(), 0);
    }
    takes.erase(std::remove_if(takes.begin(), takes.end(), [&](int t) { return t < 0 || t >= mLibrary.takeCount(); }),
                takes.end());

    // Each take's best matches merge into the global top K, whose worst distance then
    // prunes the takes still being searched.
    QMutex mutex;
    std::vector<SimilarityMatch> merged;
    int done = 0;
    const int total = static_cast<int>(takes.size());
    QtConcurrent::blockingMap(takes, [&](int takeIndex) {
        // Normalised here, into a buffer each pool thread keeps: nothing new is touched per take.
        thread_local FeatureSequence normalised;
        const LibraryTake &take = mLibrary.take(takeIndex);
        // A take none of whose clips the filter accepts (label suggestions search the labelled
        // ones only) is not worth normalising.
        bool anyClip = !options.clipFilter;
        for (int c = 0; !anyClip && c < take.cuts.clipCount(); ++c)
            anyClip = options.clipFilter(takeIndex, c);
        if (take.raw.length > 0 && anyClip && !shared.cancelled())
            mLibrary.sequence(takeIndex, normalised);
        else
            normalised.length = 0;
        TakeSearch search(shared, take, normalised, takeIndex);
        const TakeBest &best = search.run();
        QMutexLocker lock(&mutex);
        merged.insert(merged.end(), best.items().begin(), best.items().end());
        std::sort(merged.begin(), merged.end());
        if (static_cast<int>(merged.size()) > shared.topK)
            merged.resize(static_cast<size_t>(shared.topK));
        if (static_cast<int>(merged.size()) == shared.topK)
            shared.globalThreshold.store(merged.back().distance, std::memory_order_relaxed);
        ++done;
        if (onTake)
            onTake(takeIndex, best.items(), done, total);
    });
    return merged;
}

} // namespace mocapcut
