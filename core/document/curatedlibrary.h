#pragma once

#include "analysis/evaluation.h"
#include "model/cutlist.h"
#include "retrieval/labellibrary.h"

#include <QString>

#include <vector>

namespace mocapcut {

class MotionDocument;
class Project;

/**
 * Fewest curated takes a project needs before new takes get the library detector: one take
 * with a confirmed cut and a labelled clip (the unknown threshold is relative to the new take,
 * so one take is enough; more takes, more subjects, better labels).
 */
constexpr int kMinimumCuratedTakes = 1;

/**
 * Whether a take counts as curated: at least one confirmed cut and at least one labelled,
 * not excluded clip.
 */
bool isCurated(const MotionDocument &take);
/** The same on values: a take's cut list and whether it has features (e.g. in the feature cache). */
bool isCurated(const CutList &cuts, bool hasFeatures);
/** The confirmed cuts and per-clip labels curatedTakeOf() takes from a cut list (features left alone). */
void curatedCutsAndLabels(const CutList &cuts, CuratedTake &out);

/**
 * A take of a project as the library sees it: its confirmed cuts, and per clip between them
 * the label of the take's clip at its first frame (empty when unlabelled or excluded).
 * Computes the bone directions of the take (forward kinematics); null features when the take
 * has none.
 */
CuratedTake curatedTakeOf(const MotionDocument &take);

/** The curated takes of a project (in project order), leaving out `except` (the take to propose for). */
std::vector<CuratedTake> curatedTakesOf(const Project &project, const MotionDocument *except = nullptr);

/**
 * The cut list a ground truth describes, as if curated by hand: confirmed cuts where the
 * label changes (and around unlabelled gaps), each clip labelled from its segment. Returns an
 * empty string, or a translated reason the ground truth does not fit a take of frameCount frames
 * (frames beyond the take, unsorted or overlapping segments, no labels).
 */
QString curatedCutsFromTruth(const GroundTruth &truth, int frameCount, CutList &out);

} // namespace mocapcut
