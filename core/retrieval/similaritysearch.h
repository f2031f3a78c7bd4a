// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/cycleperiod.h"
#include "similaritylibrary.h"

#include <QString>

#include <atomic>
#include <functional>
#include <vector>

namespace mocapcut {

/** What to look for: frames [first, last] (inclusive) of one library take. */
struct SimilarityQuery {
    int take = 0;
    int first = 0;
    int last = -1;
};

/** How candidates are compared with the query. */
enum class SearchMethod {
    /**
     * Subsequence DTW over every take (SubsequenceDtw): free begin and end in the take,
     * local tempo 1/2..2, distance = mean cell cost per query sample. A cyclic query is
     * searched by one of its periods and matches grow into runs of that period. Default.
     */
    Subsequence,
    /** Sliding windows of fixed lengths, banded DTW with fixed ends (the first version, kept for comparison). */
    Windows,
};

/** Tuning of SimilaritySearch::run(). */
struct SearchOptions {
    int topK = 10;                   ///< matches to return
    SearchMethod method = SearchMethod::Subsequence;
    bool cyclic = true;              ///< Subsequence: search a repetitive query by one period, report runs
    float minPeriodicity = 0.5f;     ///< Subsequence: autocorrelation peak that makes a query cyclic
    float minPeriodContrast = 0.5f;  ///< Subsequence: ... and how far it must rise above the dip before it
    double minPeriodSeconds = 0.4;   ///< Subsequence: shortest period considered
    float runExtendRatio = 1.5f;     ///< Subsequence: a neighbouring period joins a run when its cost <= ratio * the run's seed
    double minLengthFactor = 0.5;    ///< Windows: shortest window, relative to the query
    double maxLengthFactor = 1.5;    ///< Windows: longest window
    int lengthSteps = 9;             ///< Windows: window lengths tried between the two
    double hopFraction = 0.125;      ///< Windows: window hop as a fraction of the query length (>= 1 sample)
    double bandFraction = 0.15;      ///< Windows: Sakoe-Chiba radius relative to the longer sequence
    double maxOverlap = 0.25;        ///< two matches may share at most this fraction of the shorter one
    bool excludeQuery = true;        ///< no matches overlapping the query itself
    bool includeClips = true;        ///< Windows: also compare whole clips of a suitable length
    std::vector<int> takes;          ///< takes to search; empty = all
    /** When set, windows must lie inside one clip for which it returns true (e.g. labelled clips). */
    std::function<bool(int take, int clip)> clipFilter;
};

/** One match: a frame range of a take and its DTW distance to the query. */
struct SimilarityMatch {
    int take = -1;
    int first = 0;              ///< first frame, inclusive
    int last = -1;              ///< last frame, inclusive
    /**
     * Subsequence: mean squared normalised feature distance per query sample along the
     * warping path (per period, averaged over a run). Windows: DTW cost / (query + match samples).
     */
    float distance = 0.0f;
    int clip = -1;              ///< clip containing the match's middle frame
    float clipCoverage = 0.0f;  ///< fraction of that clip the match covers
    bool wholeClip = false;     ///< the match is exactly that clip
    int cycles = 0;             ///< cyclic query: periods of it in this run (0 = not searched by period)

    bool operator<(const SimilarityMatch &o) const { return distance < o.distance; }
};

/**
 * Finds the stretches of a library most similar to a query on the prepared feature
 * sequences.
 *
 * Subsequence (default): one subsequence-DTW pass over each take gives, for every end
 * sample, the best alignment of the whole query ending there and its start; matches are
 * then picked best first, skipping any that overlaps a better one by more than
 * maxOverlap. A match may be half to twice as long as the query. A query that repeats
 * (autocorrelation peak, CyclePeriod) is searched by one period from its middle, and a
 * match grows into a run while the period before or after it also matches (cost within
 * runExtendRatio of the seed), so four jumping jacks find a stretch of two and one of
 * ten alike, each as a single match with its mean cost per period.
 *
 * Windows: sliding windows of 0.5x-1.5x the query length (hop 1/8 of it) plus whole
 * clips of such a length, LB_Keogh then banded DTW with early abandoning.
 *
 * Both prune with the K-th best distance found across the library so far. Takes are
 * searched in parallel (QtConcurrent, both cores); each thread has its own
 * preallocated DTW rows so the inner loop does not allocate.
 */
class SimilaritySearch {
public:
    /**
     * Called after each take with that take's matches (sorted, at most topK), the
     * number of takes done and to do. Runs on a worker thread, serialised by a mutex.
     */
    using ResultCallback = std::function<void(int take, const std::vector<SimilarityMatch> &matches, int done, int total)>;

    explicit SimilaritySearch(const SimilarityLibrary &library) : mLibrary(library) {}

    /**
     * The topK best matches over the library, best first. Returns an empty list and a
     * translated reason in *error for an invalid query. When *cancel becomes true the
     * search stops within a few windows and returns what it found so far.
     */
    std::vector<SimilarityMatch> run(const SimilarityQuery &query, const SearchOptions &options,
                                     const ResultCallback &onTake = {}, const std::atomic<bool> *cancel = nullptr,
                                     QString *error = nullptr) const;

    /** Same with an explicit query sequence (dims of the library) that belongs to no take range. */
    std::vector<SimilarityMatch> runSequence(const std::vector<float> &query, int queryTake, int queryFirst,
                                             int queryLast, const SearchOptions &options,
                                             const ResultCallback &onTake = {},
                                             const std::atomic<bool> *cancel = nullptr) const;

    /** Query samples for frames [first, last] of a take (those whose centre lies in the range). */
    std::vector<float> querySequence(const SimilarityQuery &query, QString *error = nullptr) const;

    /**
     * The period the Subsequence method finds in a query sequence (isCyclic() tells
     * whether it searches by one period), for options.cyclic and its thresholds.
     */
    CyclePeriod queryPeriod(const std::vector<float> &query, const SearchOptions &options = {}) const;

private:
    const SimilarityLibrary &mLibrary;
};

} // namespace mocapcut
