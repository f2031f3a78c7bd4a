// SPDX-License-Identifier: GPL-3.0-or-later
#include "proposalstats.h"

#include "library/curatedlibrary.h"
#include "document/project.h"

namespace mocapcut {

TakeProposalStats proposalStatsOf(const TakeData &take)
{
    TakeProposalStats s;
    const ProposalRecord &record = take.proposal;
    if (!record.isSet())
        return s;
    s.take = take.name;
    s.method = record.method;
    s.fps = record.frameTime > 0 ? 1.0 / record.frameTime : 0.0;
    s.proposed = record.cuts;
    // The user's cuts and labels decide whether the take is curated; whether the library can
    // read its features (a missing source) does not matter to what the proposal was worth.
    s.curated = isCurated(take.cuts, true);
    s.edits.proposedCuts = static_cast<int>(record.cuts.size());
    if (!s.curated)
        return s;
    CuratedTake curated;
    curatedCutsAndLabels(take.cuts, curated);
    s.curatedCuts = curated.cuts;
    s.edits = countProposalEdits(record, curated.cuts, curated.clipLabels, take.cuts.frameCount());
    return s;
}

ProjectProposalStats proposalStatsOf(const std::vector<const TakeData *> &takes)
{
    ProjectProposalStats out;
    for (size_t i = 0; i < takes.size(); ++i) {
        const TakeData *t = takes[i];
        if (!t->proposal.isSet()) {
            ++out.takesWithoutRecord;
            continue;
        }
        out.takes.push_back(proposalStatsOf(*t));
        out.takes.back().index = static_cast<int>(i);
        if (out.takes.back().curated) {
            out.pooled += out.takes.back().edits;
            ++out.curatedTakes;
        }
    }
    return out;
}

ProjectProposalStats proposalStatsOf(const Project &project)
{
    std::vector<const TakeData *> takes;
    takes.reserve(static_cast<size_t>(project.takeCount()));
    for (const MotionDocument *d : project.takes())
        takes.push_back(&d->data());
    return proposalStatsOf(takes);
}

} // namespace mocapcut
