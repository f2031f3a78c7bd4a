// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLineF>
#include <vector>

namespace mocapcut {

class CutList;

/**
 * The cut lines of one chart repaint, merged per pixel column and per kind.
 *
 * At fit-all on a one-hour take ~1,400 cuts share ~1,500 pixel columns: one
 * line per column and kind (candidate, confirmed) is all that can be seen, and
 * each kind goes to the painter in a single drawLines() call instead of one
 * call per cut. Up to two "hot" cuts (selected, hovered) are left out, so the
 * chart can draw them on top with a thicker pen and a handle. The buffers are
 * kept between repaints, so a drag step does not allocate.
 */
class CutColumns {
public:
    /** The linear frame to x mapping of the plot: x = left + (frame - first) * pixelsPerFrame. */
    struct Mapping {
        double first = 0.0;
        double left = 0.0;
        double pixelsPerFrame = 1.0;
        double x(double frame) const { return left + (frame - first) * pixelsPerFrame; }
    };

    /**
     * Collects the cuts with frames in [firstFrame, lastFrame] as vertical lines
     * from top to bottom at the centre of their pixel column, skipping the cuts
     * at skipA and skipB (pass -1 to skip none).
     */
    void build(const CutList &cuts, int firstFrame, int lastFrame, const Mapping &map, double top, double bottom,
               int skipA = -1, int skipB = -1);

    const std::vector<QLineF> &candidates() const { return mCandidates; }
    const std::vector<QLineF> &confirmed() const { return mConfirmed; }
    /** Cuts looked at by the last build() (tests: the cost is O(cuts in range)). */
    int visitedCuts() const { return mVisited; }

    /** x of the centre of the pixel column a scene x falls in; all chart lines use it. */
    static double columnCentre(double x);

private:
    std::vector<QLineF> mCandidates;
    std::vector<QLineF> mConfirmed;
    int mVisited = 0;
};

} // namespace mocapcut
