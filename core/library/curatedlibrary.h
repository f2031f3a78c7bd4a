// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/evaluation.h"
#include "document/editresult.h"
#include "document/libraryoutput.h"
#include "model/cutlist.h"
#include "model/suggestedlabel.h"
#include "retrieval/labellibrary.h"

#include <QString>

#include <memory>
#include <vector>

namespace mocapcut {

class MotionDocument;
class Project;

/**
 * Fewest curated takes a project needs before new takes get the library detector: one (the
 * unknown threshold is relative to the new take, so one take is enough; more takes, more
 * subjects, better labels).
 */
constexpr int kMinimumCuratedTakes = 1;

/**
 * Fewest labelled clips (between confirmed cuts) that make a take curated: two, so the library
 * tells at least two motions apart and has a cut whose placement it can learn. With a single
 * label every motion resembling it would be proposed as it.
 */
constexpr int kMinimumLabelledClips = 2;

/**
 * Whether a take counts as curated: every cut confirmed (no candidate left to review), at least
 * one cut, and at least kMinimumLabelledClips labelled, not excluded clips between its cuts (the
 * clips curatedTakeOf() gives the library).
 */
bool isCurated(const MotionDocument &take);
/** The same on values: a take's cut list and whether it has features (e.g. in the feature cache). */
bool isCurated(const CutList &cuts, bool hasFeatures);
/** The confirmed cuts and per-clip labels curatedTakeOf() takes from a cut list (features left alone). */
void curatedCutsAndLabels(const CutList &cuts, CuratedTake &out);

/**
 * Whether curating another take renews take's proposals (the editor's LibraryProposer and
 * `mocapcut-cli project import-truth` alike): it is not curated, and either the library
 * proposed it or it still has no decision of the user (method changepoint, no confirmed cut,
 * no label). A take of another detector the user chose keeps what it has.
 */
bool renewsWithCuration(const MotionDocument &take);

/** How many takes of the project are curated. */
int curatedTakeCount(const Project &project);

/**
 * The detector that proposes the cuts of a take added to a project with curatedTakes curated
 * takes: the library detector ("Learned from this project", kLibraryMethodId) once there are
 * kMinimumCuratedTakes, else fallback (the editor's "Detector for new takes"; the change points
 * by default). The one rule the editor (LibraryProposer::takeOpened()) and `mocapcut-cli
 * project add` both follow.
 */
QString detectorForNewTake(int curatedTakes, const QString &fallback);

/**
 * Applies the library's proposal to a take with features, as one undo entry: its cuts as
 * candidates, its labelled clips as suggestions, method "library" (MotionDocument::applyProposal(),
 * which also records it as the take's proposal).
 */
EditResult applyLibraryProposal(MotionDocument &take, const LibraryProposal &proposal);

/**
 * A take of a project as the library sees it: its confirmed cuts, and per clip between them
 * the label of the take's clip at its first frame (empty when unlabelled or excluded).
 * Computes the bone directions of the take (forward kinematics); null features when the take
 * has none.
 */
CuratedTake curatedTakeOf(const MotionDocument &take);

/** The curated takes of a project (in project order), leaving out `except` (the take to propose for). */
std::vector<CuratedTake> curatedTakesOf(const Project &project, const MotionDocument *except = nullptr);

/** The chart output of a library proposal: Q low-passed at cutoffHz and the proposal's cuts as candidates. */
std::shared_ptr<const DetectionOutput> proposalOutput(const FeatureSignal &features, double cutoffHz, const LibraryProposal &proposal);

/** The proposal's labelled clips as suggestions (unknown clips suggest nothing). */
SuggestedLabels proposalSuggestions(const LibraryProposal &proposal);

/**
 * The cut list a ground truth describes, as if curated by hand: confirmed cuts where the
 * label changes (and around unlabelled gaps), each clip labelled from its segment. Returns an
 * empty string, or a translated reason the ground truth does not fit a take of frameCount frames
 * (frames beyond the take, unsorted or overlapping segments, no labels).
 */
QString curatedCutsFromTruth(const GroundTruth &truth, int frameCount, CutList &out);

/**
 * Makes take's cuts and labels those of `curated` (from curatedCutsFromTruth()), as if curated
 * by hand: every cut removed, the curated cuts inserted as confirmed cuts, the clips labelled;
 * one undo entry. Returns an empty string or the translated reason an edit was refused.
 */
QString applyCuratedCuts(MotionDocument &take, const CutList &curated);

} // namespace mocapcut
