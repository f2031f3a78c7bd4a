// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/proposaledits.h"
#include "model/takedata.h"

#include <QString>
#include <vector>

namespace mocapcut {

class Project;

/** How the proposal of one take did (see countProposalEdits()). */
struct TakeProposalStats {
    int index = -1;               ///< of the take in the list (the project) it was scored in
    QString take;                 ///< the take's name
    QString method;               ///< the detector that proposed
    double fps = 0.0;             ///< of the take when proposed: the tolerances' frames
    bool curated = false;         ///< isCurated(): only curated takes are scored and pooled
    ProposalEdits edits;          ///< zero until the take is curated (proposedCuts always set)
    std::vector<int> proposed;    ///< proposed cut frames
    std::vector<int> curatedCuts; ///< the curated take's confirmed cuts (empty when not curated)
};

/** Every take of a project that has a proposal record, in project order, and the curated ones pooled. */
struct ProjectProposalStats {
    std::vector<TakeProposalStats> takes;
    ProposalEdits pooled;         ///< summed over the curated takes (pooled as score_cuts.py: sum, then compare)
    int curatedTakes = 0;         ///< takes in pooled
    int takesWithoutRecord = 0;   ///< takes never proposed for (added without detection, older projects)
};

/**
 * The statistics of one take: its proposal record against its confirmed cuts and the labels
 * of the clips between them (as the library sees a curated take). A take without a record
 * gives a value with an empty method.
 */
TakeProposalStats proposalStatsOf(const TakeData &take);

/** Of takes (a project file as read, or a Project's documents): the project file alone suffices, no motion, no cache. */
ProjectProposalStats proposalStatsOf(const std::vector<const TakeData *> &takes);
ProjectProposalStats proposalStatsOf(const Project &project);

} // namespace mocapcut
