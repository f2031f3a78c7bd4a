// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/candidate.h"
#include "model/featuresignal.h"

#include <algorithm>
#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>
#include <vector>

namespace mocapcut {

/**
 * What the library keeps of a take before the library-wide standardisation: the 10-Hz block
 * means of its bone directions and its change points. It depends only on the take
 * and its bone map, so the feature cache stores it and a library of a thousand curated takes
 * is built without reading their motion.
 */
struct LabelSamples {
    int n = 0;        ///< frames used (of the features and the directions)
    int skip = 0;     ///< leading reference frames skipped
    int step = 1;     ///< frames per sample
    int m = 0;        ///< samples
    double frameTime = 0.0;
    std::vector<double> means;       ///< m x 24 (kBoneDirectionDims)
    std::vector<int> changePoints;   ///< LabelLibrary::changePoints() of the take
    /**
     * Per change point, the cost it saves in penalties (the change-point detector's
     * Candidate::ratio): how clearly the movement changes there. Empty from an older cache.
     */
    std::vector<float> changePointRatios;
    /** changePoints(take, kSplitPenaltyRatio): where a clip may be split (see propose()). */
    std::vector<int> splitPoints;
    /** False for samples from a cache written before split points were kept: propose() then does not split. */
    bool hasSplitPoints = true;
    /** restBoneLengths() of the take: who performed it (empty when not known, e.g. an older cache). */
    std::vector<float> boneLengths;
};

/**
 * One curated take of a library: its features (bone angles, for the change points), its bone
 * directions (for the labels) and what the user
 * decided: the confirmed cuts and a label per clip (clipLabels.size() == cuts.size() + 1; an
 * empty label, e.g. of an unlabelled or excluded clip, keeps the clip out of the matching).
 */
struct CuratedTake {
    std::shared_ptr<const FeatureSignal> features;
    std::shared_ptr<const std::vector<float>> directions; ///< computeBoneDirections() of the take
    /** When set, used instead of features and directions (which may then be null): from the feature cache. */
    std::shared_ptr<const LabelSamples> samples;
    std::vector<int> cuts;   ///< frames, sorted
    QStringList clipLabels;
    /** restBoneLengths() of the take, when samples is not set (empty: the performer is not known). */
    std::vector<float> boneLengths;
};

/** A proposed clip [first, last] (frames) with its label, empty when unknown. */
struct ProposedClip {
    int first = 0;
    int last = 0;
    QString label;           ///< empty: unlike everything in the library
    double confidence = 0.0; ///< LabelEvidence::confidence() of its label, 0.001..1 (0 when unknown)
};

/** What the library proposes for a take. */
struct LibraryProposal {
    std::vector<int> cuts;          ///< frames, sorted
    /**
     * Per cut, LabelSamples::changePointRatios of the change point it is, 0 for a cut of the
     * split or recognition steps (or when the samples have no ratios): the evidence of a cut
     * whose next clip the library does not recognise.
     */
    std::vector<float> cutRatios;
    std::vector<ProposedClip> clips; ///< cuts.size() + 1 clips from the first motion frame to the end
    double threshold = 0.0;          ///< distance above which a clip is unknown
    double separation = 0.0;         ///< how far apart the performer's own curated exercises lie (0: not known); threshold <= it
    bool samePerformer = false;      ///< the library holds curated takes of the take's performer
    bool cancelled = false;

    /**
     * Labelled clips without a curated take of the take's performer: across performers the
     * library recognises exercises poorly (docs/EVALUATION.md), so the editor and the command
     * line say the labels need checking whatever their confidence.
     */
    bool labelledFromOtherPerformersOnly() const
    {
        return !samePerformer && std::any_of(clips.begin(), clips.end(), [](const ProposedClip &c) { return !c.label.isEmpty(); });
    }
};

/**
 * The "learned from this project" proposals: cuts from the change-point detector, clips split
 * where the library recognises two exercises at a change point of half the penalty and, with
 * the performer's own curated takes, where the recognised exercise changes (recognitioncuts.h), labels by
 * subsequence DTW of 2.5-s windows of the pelvis-frame bone
 * directions against the labelled clips of the curated takes (distances to other performers'
 * takes scaled by how much further they lie on this take), one label per clip by a Viterbi
 * over the clips (neighbours never share a known label), unknown when a clip matches worse
 * than kAcceptFactor x the median best distance of the take's samples that the performer's own
 * curated takes match best (of every sample without such takes), or worse than the performer's
 * own curated exercises lie from each other. docs/EVALUATION.md lists every setting and how it
 * was chosen.
 *
 * Built once from values (a document-layer adapter turns a Project into CuratedTakes);
 * propose() is const and thread-safe.
 */
class LabelLibrary {
public:
    /** Settings, each chosen as docs/EVALUATION.md says. */
    static constexpr double kRateHz = 10.0;         ///< analysis rate, as the change-point detector
    static constexpr double kQuerySeconds = 2.5;    ///< query window, = the change-point window
    static constexpr double kVelocityWeight = 0.7;  ///< as the similarity search
    static constexpr double kAcceptFactor = 2.0;    ///< unknown above 2 x the take's typical match (LabelEvidence::castVotes())
    /**
     * A clip keeps its label only when its summed distance to it is at most this share of its
     * distance to every other label: an exercise the library does not know tends to be about
     * as far from several labels, a known one clearly nearer to its own.
     */
    static constexpr double kDistinctRatio = 0.95;
    /**
     * Split candidates are the change points at this share of the detector's penalty. A clip
     * between two change points is split at them where its parts are two exercises the
     * library knows (each keeps its label by the rules above), so a cut the change points
     * missed at the full penalty is still proposed.
     */
    static constexpr double kSplitPenaltyRatio = 0.5;
    /**
     * Two takes are of the same performer when every feature bone's rest length differs by at
     * most this share (the takes of one performer share a skeleton; different people differ by
     * a few per cent). Not tuned on scores.
     */
    static constexpr double kSamePerformerTolerance = 0.01;
    static constexpr int kHop = 5;                  ///< query and library windows every 0.5 s
    static constexpr int kTopK = 2;                 ///< library windows per label aligned by DTW
    /** Own windows the separation (LabelEvidence::separation) is measured on, evenly spread: bounds its cost on a large library. */
    static constexpr int kSeparationWindows = 256;

    LabelLibrary();
    ~LabelLibrary();
    LabelLibrary(LabelLibrary &&) noexcept;
    LabelLibrary &operator=(LabelLibrary &&) noexcept;

    /** Builds the library (standardisation, window index). */
    static LabelLibrary build(const std::vector<CuratedTake> &takes, const std::atomic<bool> *cancel = nullptr);

    /** No labelled sample: nothing to learn from (the caller falls back to the change points). */
    bool isEmpty() const;
    /** Curated takes with at least one labelled clip. */
    int takeCount() const;
    /** The sorted labels the library knows. */
    QStringList vocabulary() const;
    /** Whether two restBoneLengths() are of the same performer (kSamePerformerTolerance); false when either is empty. */
    static bool samePerformer(const std::vector<float> &a, const std::vector<float> &b);

    /** Cuts and labelled clips for a take: its features, computeBoneDirections() and restBoneLengths() (may be empty). */
    LibraryProposal propose(const FeatureSignal &take, const std::vector<float> &directions, const std::vector<float> &boneLengths,
                            const std::atomic<bool> *cancel = nullptr) const;
    /** The same from the take's samplesOf() (e.g. from the feature cache): no motion needed. */
    LibraryProposal propose(const LabelSamples &samples, const std::atomic<bool> *cancel = nullptr) const;

    /** What build() needs of a take (see LabelSamples); m = 0 when the take is too short or has no directions. */
    static LabelSamples samplesOf(const FeatureSignal &take, const std::vector<float> &directions,
                                  const std::vector<float> &boneLengths = {});

    /**
     * Fills in what samples from an older feature cache lack, from the take's features: the
     * split points, and the change points' ratios (the change points themselves are the
     * cache's, computed from the same features).
     */
    static void completeFromFeatures(const FeatureSignal &take, LabelSamples &samples);

    /** The change-point cuts, frames; penaltyRatio scales the shipped penalty. */
    static std::vector<int> changePoints(const FeatureSignal &take, double penaltyRatio = 1.0);

private:
    struct Data;
    std::unique_ptr<Data> d;
};

/**
 * The proposal's cuts as candidates (kind Score, detector "library"): score = the confidence
 * of the clip the cut starts (0 when unknown).
 */
CandidateList libraryCandidates(const LibraryProposal &proposal);

} // namespace mocapcut
