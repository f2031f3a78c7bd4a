// SPDX-License-Identifier: GPL-3.0-or-later
// Step 5b of the library detector on hand-made label evidence: where a clip's evidence changes
// from one known exercise to another it is cut there, never into motion unlike every label, not
// between two labels only other performers' takes have, and a change point inside one
// recognised exercise next to such a cut is dropped.
#include "retrieval/recognitioncuts.h"

#include <QTest>

#include <limits>

using namespace mocapcut;

namespace {

constexpr int kMinClip = 15; // 1.5 s at 10 Hz, the change-point detector's minimum clip

/**
 * Evidence of m samples over three labels: runs[i] = (first sample, label) with label -1 for
 * motion far from every label; a sample is at distance 1 from its run's label and 10 from the
 * others (threshold 5), so it votes for its run's label.
 */
LabelEvidence evidenceOf(int m, const std::vector<std::pair<int, int>> &runs, std::vector<char> ownLabel = {1, 1, 1})
{
    LabelEvidence e;
    e.m = m;
    e.labels = 3;
    e.ownPerformer = true;
    e.ownLabel = std::move(ownLabel);
    e.distance.assign(static_cast<size_t>(m) * 3, 10.0f);
    for (size_t r = 0; r < runs.size(); ++r) {
        const int end = r + 1 < runs.size() ? runs[r + 1].first : m;
        for (int t = runs[r].first; t < end; ++t)
            if (runs[r].second >= 0)
                e.distance[static_cast<size_t>(t) * 3 + static_cast<size_t>(runs[r].second)] = 1.0f;
    }
    e.castVotes();
    e.threshold = 5.0;
    for (int t = 0; t < m; ++t) {
        int best = -1;
        for (int l = 0; l < 3; ++l)
            if (e.distance[static_cast<size_t>(t) * 3 + static_cast<size_t>(l)] <= e.threshold)
                best = l;
        e.vote[static_cast<size_t>(t)] = best;
    }
    return e;
}

} // namespace

class TestRecognitionCuts : public QObject {
    Q_OBJECT

private slots:
    /** One clip holding label 0 then label 1: cut where the evidence changes. */
    void cutsWhereTheExerciseChanges()
    {
        const LabelEvidence e = evidenceOf(60, {{0, 0}, {27, 1}});
        const RecognitionCuts r = cutWhereRecognitionChanges({0, 60}, e, kMinClip);
        QCOMPARE(r.edges, (std::vector<int>{0, 27, 60}));
        QCOMPARE(r.recognised, (std::vector<int>{27}));
    }

    /** Three exercises in one clip: the parts are split again. */
    void splitsThePartsAgain()
    {
        const LabelEvidence e = evidenceOf(90, {{0, 0}, {30, 1}, {62, 2}});
        QCOMPARE(cutWhereRecognitionChanges({0, 90}, e, kMinClip).edges, (std::vector<int>{0, 30, 62, 90}));
    }

    /**
     * Every part is at least a minimum clip: a run of another exercise too short to be most of
     * one (6 samples at the end) is not cut off; one of 10 is, a minimum clip from the end.
     */
    void keepsTheMinimumClip()
    {
        QCOMPARE(cutWhereRecognitionChanges({0, 40}, evidenceOf(40, {{0, 0}, {34, 1}}), kMinClip).edges, (std::vector<int>{0, 40}));
        QCOMPARE(cutWhereRecognitionChanges({0, 40}, evidenceOf(40, {{0, 0}, {30, 1}}), kMinClip).edges, (std::vector<int>{0, 25, 40}));
    }

    /** Motion unlike every label is not a known exercise: no part of it gets cut off as one. */
    void unknownMotionIsNotCut()
    {
        const LabelEvidence e = evidenceOf(60, {{0, 0}, {30, -1}});
        QCOMPARE(cutWhereRecognitionChanges({0, 60}, e, kMinClip).edges, (std::vector<int>{0, 60}));
    }

    /** Two labels only other performers' takes have are no evidence to cut on; one own label is. */
    void needsOneOfThePerformersOwnLabels()
    {
        const std::vector<std::pair<int, int>> runs{{0, 0}, {30, 1}};
        QCOMPARE(cutWhereRecognitionChanges({0, 60}, evidenceOf(60, runs, {0, 0, 1}), kMinClip).edges, (std::vector<int>{0, 60}));
        QCOMPARE(cutWhereRecognitionChanges({0, 60}, evidenceOf(60, runs, {0, 1, 0}), kMinClip).edges, (std::vector<int>{0, 30, 60}));
    }

    /**
     * A change point late inside the second exercise (at 48, label 1 on both sides) next to the
     * recognition cut at 30: the cut replaces it. The change point at 80, where label 1 turns
     * into label 2, stays.
     */
    void replacesTheChangePointInsideOneExercise()
    {
        const LabelEvidence e = evidenceOf(110, {{0, 0}, {30, 1}, {80, 2}});
        const RecognitionCuts r = cutWhereRecognitionChanges({0, 48, 80, 110}, e, kMinClip);
        QCOMPARE(r.edges, (std::vector<int>{0, 30, 80, 110}));
        QCOMPARE(r.recognised, (std::vector<int>{30}));
    }

    /** Without a second label there is nothing to tell apart. */
    void oneLabelCutsNothing()
    {
        LabelEvidence e = evidenceOf(60, {{0, 0}, {30, 1}});
        e.labels = 1;
        e.ownLabel = {1};
        e.distance.assign(60, 1.0f);
        QCOMPARE(cutWhereRecognitionChanges({0, 60}, e, kMinClip).edges, (std::vector<int>{0, 60}));
    }
};

QTEST_GUILESS_MAIN(TestRecognitionCuts)
#include "tst_recognitioncuts.moc"
