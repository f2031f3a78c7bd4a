// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "labellibrary.h"

#include "analysis/changepointdetector.h"

#include <QString>

#include <atomic>
#include <vector>

namespace mocapcut {

/**
 * What the "Automatic" detector decided for a project's new takes, and the evidence: the
 * protocol's edits (delete, insert, drag of a cut more than 0.1 s off; docs/EVALUATION.md)
 * that each detector's proposals would have needed on the project's curated takes, each take
 * held out from the library in turn.
 */
struct DetectorChoice {
    QString method = QString::fromLatin1(ChangePointDetector::kId); ///< "changepoint" or "library"
    double param = 0.5;           ///< the change points' sensitivity (DetectorChooser::kChangePointSensitivity)
    int heldOutTakes = 0;         ///< curated takes the choice was measured on
    double libraryEdits = 0.0;    ///< edits per take from the library's proposals
    double changepointEdits = 0.0; ///< edits per take from the change points
    double byHand = 0.0;          ///< cuts per take (every one inserted by hand)
    bool cancelled = false;

    /** Why, in the user's language: "Learned from this project: 2.1 edits per take vs 3.4 for change points, on 7 curated takes." */
    QString explanation() const;
};

/**
 * Leave-one-take-out over curated takes: for each (at most kMaxHeldOutTakes, spread over the
 * list), the library of the others proposes, and the change-point detector proposes at its
 * shipped sensitivity (kChangePointSensitivity); the library is chosen when its total edits are
 * no more than the change points' (on a tie its label suggestions are the difference), else the
 * change points. With one curated take there is nothing to hold out: the library (as without a
 * choice); with none, the change points. The sensitivity is not chosen: picked by fewest edits
 * on the curated takes it lost true cuts on held-out takes (docs/EVALUATION.md, "The project's
 * own numbers, and the automatic choice").
 */
class DetectorChooser {
public:
    /** The change points' sensitivity the choice measures and proposes with: the detector's default. */
    static constexpr double kChangePointSensitivity = 0.5;
    /** Held-out takes at most: bounds the time for a large library (each holds one library build and one proposal). */
    static constexpr int kMaxHeldOutTakes = 40;

    static DetectorChoice choose(const std::vector<CuratedTake> &curated, const std::atomic<bool> *cancel = nullptr);

    /** The protocol's edits to turn proposed into curated (frames; fps of the take). */
    static int edits(const std::vector<int> &proposed, const std::vector<int> &curated, double fps, int frameCount);
};

} // namespace mocapcut
