// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"

namespace mocapcut {

class MotionDocument;

/**
 * How far a dragged cut may go. Every clip keeps the minimum length the editing rules use
 * elsewhere: the detection parameters' minClipSeconds(), the distance a re-detection keeps its
 * candidates from a confirmed cut. A drag past a neighbour stops that far from it instead of a
 * frame before it.
 */
class CutDrag {
public:
    /** The shortest clip a drag leaves, in frames (at least 1): minClipSeconds() of doc's detection parameters. */
    static int minClipFrames(const MotionDocument &doc);
    /**
     * Nearest frame to frame to move cut index of cuts to that leaves the clips on either side
     * (from frame 0 and to the take's end for the first and last cut) at least minClipFrames long.
     * A cut already closer than that to a neighbour may stay where it is but not come closer.
     */
    static int clampTarget(const CutList &cuts, int index, int frame, int minClipFrames);
    /** clampTarget() with doc's cuts and minClipFrames(doc). */
    static int clampTarget(const MotionDocument &doc, int index, int frame);
};

} // namespace mocapcut
