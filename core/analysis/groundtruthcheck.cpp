// SPDX-License-Identifier: GPL-3.0-or-later
#include "groundtruthcheck.h"

#include <QCoreApplication>
#include <algorithm>
#include <set>

namespace mocapcut {

QString cutWindowProblem(const GroundTruth &truth)
{
    std::set<int> withWindow;
    for (const GroundTruth::Window &w : truth.windows) {
        if (std::find(truth.cuts.begin(), truth.cuts.end(), w.cut) == truth.cuts.end())
            return QCoreApplication::translate("Evaluation", "cut %1: window %2\u2013%3 names a cut that is not in \"cuts\"")
                .arg(w.cut).arg(w.first).arg(w.last);
        if (w.cut < w.first || w.cut > w.last)
            return QCoreApplication::translate("Evaluation", "cut %1: window %2\u2013%3 does not contain it")
                .arg(w.cut).arg(w.first).arg(w.last);
        if (!withWindow.insert(w.cut).second)
            return QCoreApplication::translate("Evaluation", "cut %1 has more than one window").arg(w.cut);
    }
    return {};
}

QString segmentOrderProblem(const std::vector<GroundTruth::Segment> &segments)
{
    int previousEnd = -1;
    for (size_t i = 0; i < segments.size(); ++i) {
        const GroundTruth::Segment &s = segments[i];
        const int n = static_cast<int>(i) + 1;
        if (s.start < 0 || s.end < s.start)
            return QCoreApplication::translate("Evaluation", "segment %1 has start %2 and end %3").arg(n).arg(s.start).arg(s.end);
        if (s.start <= previousEnd)
            return QCoreApplication::translate("Evaluation", "segment %1 starts at frame %2, before the previous segment ends (%3): segments must be sorted and not overlap")
                .arg(n).arg(s.start).arg(previousEnd);
        previousEnd = s.end;
    }
    return {};
}

} // namespace mocapcut
