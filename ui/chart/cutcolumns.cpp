// SPDX-License-Identifier: GPL-3.0-or-later
#include "cutcolumns.h"

#include "model/cutlist.h"

#include <cmath>

namespace mocapcut {

double CutColumns::columnCentre(double x)
{
    return std::round(x) + 0.5;
}

void CutColumns::build(const CutList &cuts, int firstFrame, int lastFrame, const Mapping &map, double top,
                       double bottom, int skipA, int skipB)
{
    mCandidates.clear();
    mConfirmed.clear();
    mVisited = 0;
    // Columns are visited left to right, so "already drawn" is just the last column of each kind.
    double lastCandidate = -1e300;
    double lastConfirmed = -1e300;
    for (int i = cuts.lowerBound(firstFrame); i < cuts.cutCount(); ++i) {
        const Cut &c = cuts.cut(i);
        if (c.frame > lastFrame)
            break;
        ++mVisited;
        if (c.frame == skipA || c.frame == skipB)
            continue;
        const double x = columnCentre(map.x(c.frame));
        double &last = c.isConfirmed() ? lastConfirmed : lastCandidate;
        if (x == last)
            continue;
        last = x;
        (c.isConfirmed() ? mConfirmed : mCandidates).emplace_back(x, top, x, bottom);
    }
}

} // namespace mocapcut
