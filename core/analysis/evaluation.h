// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <array>
#include <optional>
#include <vector>

namespace mocapcut {

/**
 * Human segmentation of one take (docs/EVALUATION.md): the frames where the action
 * label changes, optionally with the transition window an annotator marked around
 * each cut. Same JSON as ../shared/tools/score_cuts.py reads:
 * {"take", "fps" (or "frameTime"), "frames", "cuts": [frame, ...],
 *  optional "cut_windows": [{"cut", "window_first", "window_last"}, ...]}.
 * Frames are 0-based MOTION rows.
 */
struct GroundTruth {
    /** An annotated transition region [first, last] that belongs to one cut. */
    struct Window {
        int cut = 0;
        int first = 0;
        int last = 0;
    };

    /** A labelled frame range [start, end] of the optional "segments" array. */
    struct Segment {
        int start = 0;
        int end = 0;
        QString label;         ///< empty when the segment has no "label"
    };

    QString take;              ///< "take" field, or the file's base name
    double fps = 0.0;          ///< frames per second the tolerance is converted with
    int frames = 0;            ///< frame count of the take (0 if the file does not say)
    std::vector<int> cuts;     ///< in file order
    std::vector<Window> windows;
    std::vector<Segment> segments; ///< in file order, as written (fitsTake() checks them)

    /**
     * Whether the segments can serve as the curated cuts and labels of a take of `frameCount`
     * frames: at least one segment, every one labelled, start <= end < frameCount, sorted and
     * not overlapping. Returns an empty string or a translated reason.
     */
    QString segmentProblem(int frameCount) const;

    /**
     * Parses the JSON and checks it against itself (cutWindowProblem(), segmentOrderProblem());
     * on failure returns nullopt and a translated reason in *error.
     */
    static std::optional<GroundTruth> fromJson(const QByteArray &json, QString *error = nullptr);
    /** Reads and parses a file; the error names the file. */
    static std::optional<GroundTruth> readFile(const QString &path, QString *error = nullptr);
};

/** One detected cut matched to one true cut. */
struct CutMatch {
    int detected = 0;   ///< frame
    int truth = 0;      ///< frame
    double offsetSeconds = 0.0; ///< |detected - truth| / fps
};

/** Counts of one take (or pooled over takes) at one tolerance. */
struct MatchCounts {
    int matched = 0;
    int detected = 0;
    int truth = 0;
    double sumAbsOffsetSeconds = 0.0;

    double precision() const { return detected > 0 ? double(matched) / detected : 0.0; }
    double recall() const { return truth > 0 ? double(matched) / truth : 0.0; }
    double f1() const
    {
        const double p = precision(), r = recall();
        return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
    }
    /** Mean |offset| of the matches in seconds, or a negative value when nothing matched. */
    double meanAbsOffsetSeconds() const { return matched > 0 ? sumAbsOffsetSeconds / matched : -1.0; }
    /** Pooling as score_cuts.py does it: sum the counts, then divide. */
    MatchCounts &operator+=(const MatchCounts &o)
    {
        matched += o.matched;
        detected += o.detected;
        truth += o.truth;
        sumAbsOffsetSeconds += o.sumAbsOffsetSeconds;
        return *this;
    }
};

/**
 * What a user must do in the editor to turn a cut list into the ground truth.
 * deletes: detected cuts that match nothing; inserts: true cuts nothing matched;
 * drags: matched cuts further than the drag tolerance from their true cut.
 */
struct EditCount {
    int deletes = 0;
    int inserts = 0;
    int drags = 0;
    int total() const { return deletes + inserts + drags; }
    EditCount &operator+=(const EditCount &o)
    {
        deletes += o.deletes;
        inserts += o.inserts;
        drags += o.drags;
        return *this;
    }
};

/** The result of matching one take's detections against its ground truth. */
struct MatchResult {
    MatchCounts counts;
    std::vector<CutMatch> matches;    ///< sorted by true cut frame
    std::vector<int> unmatchedDetected;
    std::vector<int> unmatchedTruth;

    /** Edits starting from these detections. */
    EditCount editsFromCandidates(double dragToleranceSeconds) const;
    /** Edits starting from an empty timeline: every true cut inserted by hand. */
    EditCount editsFromEmpty() const;
};

/**
 * Matches detections to true cuts one-to-one, nearest first (greedy by distance),
 * exactly as score_cuts.py: a pair is allowed when |det - cut| <= tol * fps, or,
 * when the cut has a window, when det lies in [first - tol*fps, last + tol*fps];
 * pairs are taken in order of (|det - cut|, distance to the window, cut index,
 * detection index). Detections are deduplicated and sorted first.
 */
MatchResult matchCuts(const GroundTruth &truth, std::vector<int> detections, double toleranceSeconds);

/** The protocol's tolerances (docs/EVALUATION.md): +-0.25 s, +-0.5 s (headline), +-1.0 s. */
constexpr std::array<double, 3> kEvaluationTolerances{0.25, 0.5, 1.0};

/**
 * Default drag tolerance: a matched cut closer than this to its true cut needs no
 * drag. 0.1 s is the resolution of the public annotations (12-frame blocks at 120 fps),
 * so a smaller offset is not an error a user could see or fix.
 */
constexpr double kDefaultDragToleranceSeconds = 0.1;

} // namespace mocapcut
