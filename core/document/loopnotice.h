// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"

#include <QString>
#include <QVarLengthArray>

namespace mocapcut {

/**
 * The loop ranges a cut edit clears (or, later in a drag, keeps again), told to the user.
 *
 * A request takes a snapshot of the clips it may touch before pushing its command and
 * another after; notice() compares them by frames. The snapshots live on the stack for the
 * few clips a cut edit touches (a drag step takes two), so a drag does not allocate here.
 */
class LoopNotice {
public:
    /** The set loop ranges of clips [firstClip, lastClip] of cuts (clamped to its clips). */
    static LoopNotice of(const CutList &cuts, int firstClip, int lastClip);
    /** Every clip's. */
    static LoopNotice of(const CutList &cuts) { return of(cuts, 0, cuts.clipCount() - 1); }

    /**
     * A translated sentence for the status bar: which loop ranges of before are gone in after
     * ("The loop of clip 3 (frames 272-404) no longer fits inside the clip and was cleared..."),
     * or which of after are back; empty when the same ranges are there.
     */
    static QString notice(const LoopNotice &before, const LoopNotice &after);

private:
    struct Entry {
        int clip;
        LoopRange loop;
    };
    /** The entries of a whose frames are not in b. */
    static QVarLengthArray<Entry, 4> missing(const LoopNotice &a, const LoopNotice &b);

    QVarLengthArray<Entry, 4> mLoops;
};

} // namespace mocapcut
