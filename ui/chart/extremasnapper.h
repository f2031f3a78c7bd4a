// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace mocapcut {

/**
 * Frames of the local extrema of the filtered signal, where a dragged cut
 * snaps to (the paper's candidates sit on extrema, so a user correcting one
 * usually wants the neighbouring extremum). Plateaus count once, at their middle.
 */
class ExtremaSnapper {
public:
    void setSignal(const std::vector<float> &filtered);
    const std::vector<int> &extrema() const { return mExtrema; }
    /** The extremum nearest frame if it is within tolerance frames, else frame itself. */
    int snap(int frame, double tolerance) const;

private:
    std::vector<int> mExtrema;
};

} // namespace mocapcut
