// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace mocapcut {

/**
 * The library detector's label evidence for one take (docs/EVALUATION.md, "The library
 * detector", steps 3 and 6): per 10-Hz sample and label the distance of the take's window there
 * to the label (infinity: nothing matched), each sample's vote (its nearest label within the
 * unknown threshold, else -1) and the threshold, with the rules that turn sums of it into labels.
 */
struct LabelEvidence {
    int m = 0;
    int labels = 0;
    std::vector<float> distance; ///< m x max(labels, 1), row-major
    std::vector<int> vote;       ///< m
    double threshold = 0.0;      ///< the unknown threshold (castVotes())
    /**
     * How far apart the performer's own curated exercises lie: the median distance of a window of
     * one of its labels to the nearest window of another of its labels (0: not known, e.g. no own
     * takes or only one own label). A sample farther from its nearest label than that is as far
     * as a different exercise is, whatever the take's own matches look like.
     */
    double separation = 0.0;
    bool ownPerformer = false;   ///< the library holds takes of this take's performer
    std::vector<char> ownLabel;  ///< per label: the performer's own curated takes have it
    std::vector<char> ownNearest; ///< m, or empty: the sample's nearest label is in the performer's own takes

    /** Distance of sample t to label l, at most 1e6 (so sums of unmatched samples stay finite). */
    double at(int t, int l) const;
    /**
     * The cost of explaining sample t by label l: its distance, at most the threshold, which is
     * what the sample costs as unknown. A window straddling two exercises is far from every
     * label; capped, it cannot outweigh the samples that do match.
     */
    double cost(int t, int l) const;

    /** Summed cost() of samples [a, b) for each label (s gets labels values): what steps 5, 5b and 6 compare. */
    void costs(int a, int b, std::vector<double> &s) const;

    /**
     * Whether a clip of samples [a, b) with summed costs s keeps known label l: a sample of it
     * votes for l and its sum for l is at most kDistinctRatio x its sum for every other label.
     */
    bool keepsLabel(int a, int b, int l, const std::vector<double> &s) const;

    /**
     * The confidence of label l for the clip of samples [a, b): per sample that votes for l, how
     * much nearer it is to l than to the next label (1 - distance to l / distance to the next;
     * 1 without another label, 0 when the next is at distance 0 too), a sample voting otherwise
     * counting 0, averaged over the clip.
     * Unlike the share of votes, it falls where the nearest label is hardly nearer than another,
     * as across performers for exercises the library does not know (docs/EVALUATION.md).
     */
    double confidence(int a, int b, int l) const;

    /**
     * Sets the threshold and the votes under it. The threshold is kAcceptFactor x the median
     * best distance over the samples whose nearest label is one of the performer's own takes'
     * (ownNearest), over every sample when there are none: the typical distance of a match of
     * this performer's motion; and at most the separation, when known. Over every sample, a take
     * that is mostly exercises the library does not know moves the median with them and lets
     * them take known labels; over the own-nearest samples it still moves when those exercises
     * are nearest one of the performer's own labels, which the separation bounds.
     */
    void castVotes();
};

/** The median of v (the mean of the two middle values for an even count); 0 when v is empty. */
double medianOf(std::vector<double> v);

} // namespace mocapcut
