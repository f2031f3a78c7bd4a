// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * The frames of a clip that play as a seamless loop (Make Loop): take frames [first, last],
 * whole cycles whose last frame flows into the first. Export writes these frames instead of
 * the clip's. A loop range always lies inside its clip: the cut edits keep it with the clip
 * that holds its frames and clear it when a cut lands inside it (see CutList).
 */
struct LoopRange {
    int first = -1;
    int last = -1;
    int cycles = 0;  ///< whole cycles it spans, as Make Loop found them; 0 when not known

    bool isSet() const { return first >= 0 && last > first; }
    int frameCount() const { return isSet() ? last - first + 1 : 0; }
    /** Set and inside frames [clipFirst, clipLast]. */
    bool fitsIn(int clipFirst, int clipLast) const { return isSet() && first >= clipFirst && last <= clipLast; }
    /** The same frames (the cycle count aside). */
    bool sameFrames(const LoopRange &o) const { return first == o.first && last == o.last; }
    bool operator==(const LoopRange &o) const { return first == o.first && last == o.last && cycles == o.cycles; }
    bool operator!=(const LoopRange &o) const { return !(*this == o); }
};

/** What the user says about a clip; travels with the clip when cuts move. */
struct ClipAttributes {
    QString label;          ///< free text ("walk", "kick"); may be empty
    bool excluded = false;  ///< left out of export
    LoopRange loop;         ///< unset unless the user made the clip a loop

    bool operator==(const ClipAttributes &o) const { return label == o.label && excluded == o.excluded && loop == o.loop; }
    bool operator!=(const ClipAttributes &o) const { return !(*this == o); }
};

/**
 * A clip as seen from outside the cut list: the inclusive frame range between
 * two consecutive cuts (or the take's ends) plus its attributes.
 */
struct Clip {
    int index = -1;
    int first = 0;          ///< first frame, inclusive
    int last = -1;          ///< last frame, inclusive
    QString label;
    bool excluded = false;
    LoopRange loop;         ///< as set by the user; see hasLoop()

    int frameCount() const { return last - first + 1; }
    /** The loop range is set and lies inside the clip (what export honours). */
    bool hasLoop() const { return loop.fitsIn(first, last); }
    bool contains(int frame) const { return frame >= first && frame <= last; }
    bool operator==(const Clip &o) const
    {
        return index == o.index && first == o.first && last == o.last && label == o.label
            && excluded == o.excluded && loop == o.loop;
    }
};

} // namespace mocapcut
