// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/clip.h"

#include <QString>
#include <vector>

namespace mocapcut {

class Project;
struct TakeData;

/** A labelled clip somewhere in a project's library of takes. */
struct LibraryClip {
    int take = -1;          ///< index of the take in the project
    QString takeName;
    int clip = -1;          ///< 0-based index of the clip in its take
    int first = 0;          ///< take frames [first, last], inclusive
    int last = -1;
    double frameTime = 0.0; ///< seconds per frame of the take (0 when not known)
    QString label;
    LoopRange loop;         ///< set when the clip plays as a loop (Clip::hasLoop())
    bool excluded = false;  ///< marked "exclude from export"

    int frameCount() const { return last - first + 1; }
    double seconds() const { return frameCount() * frameTime; }
    bool operator==(const LibraryClip &o) const
    {
        return take == o.take && clip == o.clip && first == o.first && last == o.last && label == o.label && loop == o.loop
            && excluded == o.excluded;
    }
};

/**
 * Every clip of the takes whose label is label, ignoring case ("jumpjack" finds "JumpJack"),
 * in take order, then clip order. An empty label finds every labelled clip. Reads only the
 * cut lists, so a library opened from its caches is searched without reading a take.
 */
std::vector<LibraryClip> findLibraryClips(const Project &project, const QString &label);
/** The same on the takes as read from a project file (`mocapcut-cli project clips`). */
std::vector<LibraryClip> findLibraryClips(const std::vector<TakeData> &takes, const QString &label);

} // namespace mocapcut
