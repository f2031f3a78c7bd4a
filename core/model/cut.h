// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "candidate.h"

#include <cstdint>

namespace mocapcut {

/** Whether a cut was proposed by a detector or decided by the user. */
enum class CutState : std::uint8_t {
    Candidate, ///< proposed by a detector (drawn dashed); replaced when detection reruns
    Confirmed  ///< inserted, dragged or accepted by the user; kept when detection reruns
};

/**
 * A cut point: the first frame of a new clip. Frames are 0-based MOTION rows
 * and a cut is always in 1 ... frameCount-1 (a cut at 0 would make an empty clip).
 */
struct Cut {
    int frame = 0;
    CutState state = CutState::Confirmed;
    Candidate evidence;   ///< why a detector proposed it (meaningful for candidates only)

    bool isConfirmed() const { return state == CutState::Confirmed; }
    bool operator==(const Cut &o) const
    {
        return frame == o.frame && state == o.state && evidence == o.evidence;
    }
    bool operator!=(const Cut &o) const { return !(*this == o); }
};

} // namespace mocapcut
