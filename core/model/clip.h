#pragma once

#include <QString>

namespace mocapcut {

/** What the user says about a clip; travels with the clip when cuts move. */
struct ClipAttributes {
    QString label;          ///< free text ("walk", "kick"); may be empty
    bool excluded = false;  ///< left out of export

    bool operator==(const ClipAttributes &o) const { return label == o.label && excluded == o.excluded; }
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

    int frameCount() const { return last - first + 1; }
    bool contains(int frame) const { return frame >= first && frame <= last; }
    bool operator==(const Clip &o) const
    {
        return index == o.index && first == o.first && last == o.last && label == o.label
            && excluded == o.excluded;
    }
};

} // namespace mocapcut
