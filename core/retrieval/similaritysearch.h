#pragma once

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

/** Tuning of SimilaritySearch::run(). */
struct SearchOptions {
    int topK = 10;                   ///< matches to return
    double minLengthFactor = 0.5;    ///< shortest window, relative to the query
    double maxLengthFactor = 1.5;    ///< longest window
    int lengthSteps = 9;             ///< window lengths tried between the two
    double hopFraction = 0.125;      ///< window hop as a fraction of the query length (>= 1 sample)
    double bandFraction = 0.15;      ///< Sakoe-Chiba radius relative to the longer sequence
    double maxOverlap = 0.25;        ///< two matches may share at most this fraction of the shorter one
    bool excludeQuery = true;        ///< no matches overlapping the query itself
    bool includeClips = true;        ///< also compare whole clips of a suitable length
    std::vector<int> takes;          ///< takes to search; empty = all
    /** When set, windows must lie inside one clip for which it returns true (e.g. labelled clips). */
    std::function<bool(int take, int clip)> clipFilter;
};

/** One match: a frame range of a take and its DTW distance to the query. */
struct SimilarityMatch {
    int take = -1;
    int first = 0;              ///< first frame, inclusive
    int last = -1;              ///< last frame, inclusive
    float distance = 0.0f;      ///< DTW cost / (query + match samples): mean squared normalised feature distance
    int clip = -1;              ///< clip containing the match's middle frame
    float clipCoverage = 0.0f;  ///< fraction of that clip the match covers
    bool wholeClip = false;     ///< the match is exactly that clip

    bool operator<(const SimilarityMatch &o) const { return distance < o.distance; }
};

/**
 * Finds the stretches of a library most similar to a query with banded DTW on the
 * prepared feature sequences. Candidates are sliding windows of 0.5x-1.5x the query
 * length (hop 1/8 of it) over every take, plus whole clips of such a length. Each
 * window is first checked against LB_Keogh, then against DTW with early abandoning,
 * both with the current pruning threshold: the K-th best distance found in the take
 * and across the library. Within a take overlapping matches are suppressed (the
 * better one stays), so a long stretch of the same motion gives a few matches, not hundreds.
 *
 * Takes are searched in parallel (QtConcurrent, both cores); each thread has its own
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

private:
    const SimilarityLibrary &mLibrary;
};

} // namespace mocapcut
