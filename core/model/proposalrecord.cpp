// SPDX-License-Identifier: GPL-3.0-or-later
#include "proposalrecord.h"

namespace mocapcut {

ProposalRecord ProposalRecord::ofCandidates(const QString &method, const CutList &cuts, SuggestedLabels labels, double frameTime)
{
    ProposalRecord r;
    r.method = method;
    r.frameTime = frameTime;
    for (const Cut &c : cuts.cuts())
        if (!c.isConfirmed())
            r.cuts.push_back(c.frame);
    r.labels = std::move(labels);
    return r;
}

} // namespace mocapcut
