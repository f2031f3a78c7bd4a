// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/** One animation of an exported file that holds several (glTF, FBX): frames [first, last] of the motion, under a name. */
struct AnimationClip {
    QString name;
    int first = 0;
    int last = 0;
};

} // namespace mocapcut
