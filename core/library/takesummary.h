// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/proposalrecord.h"
#include "model/takedata.h"

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

namespace mocapcut {

class MotionDocument;

/** Where a take is in the curator's day: curated, proposed for (awaiting review), or neither. */
enum class CurationState {
    Uncurated,  ///< not curated, and no detector's proposal recorded
    Proposed,   ///< not curated, with a proposal to review (ProposalRecord set)
    Curated     ///< isCurated(): confirmed cuts and enough labelled clips for the library
};

/**
 * The confidence of a take's proposal: the least confident label it proposed (0..1), so a
 * take is only as trustworthy as its weakest guess. A proposal that labelled nothing (every
 * clip unknown to the library, or a detector that proposes cuts only) has confidence 0:
 * nothing was recognised. A take without a proposal has none (-1).
 */
double proposalConfidence(const ProposalRecord &proposal);
constexpr double kNoConfidence = -1.0;

/**
 * What the take browser shows and filters on, per take: a small value built from TakeData
 * alone (no motion), shared by the editor's Takes panel and `mocapcut-cli project show`.
 */
struct TakeSummary {
    QString name;
    QString sourcePath;        ///< relative to the project when known, else absolute (folders often name the performer)
    QStringList labels;        ///< the clip labels used, unique, in clip order
    CurationState curation = CurationState::Uncurated;
    SourceState source = SourceState::Ok;
    bool modified = false;
    int frames = 0;
    int clips = 0;
    double confidence = kNoConfidence;  ///< proposalConfidence(); kNoConfidence without a proposal
    qint64 editedMs = 0;                ///< TakeData::editedMs: last edit, ms since the epoch (UTC); 0 = never
    /** name, source path and labels, lower case, one per line: what text terms are looked up in. */
    QString haystack;

    /** The order "Next Take to Review" follows: least confident first, no proposal counting as 0. */
    double reviewConfidence() const { return confidence < 0.0 ? 0.0 : confidence; }
};

/**
 * The take "Next Take to Review" goes to after current (a take index, -1 for none; takes(i)
 * is take i's summary): among the candidates (take indices, e.g. the takes a filter shows) that are not
 * curated and whose source is there, least confident first (reviewConfidence(), then project
 * order); the one after current in that order, else the first. -1 when there is none.
 */
int nextTakeToReview(const std::function<const TakeSummary &(int)> &takes, const std::vector<int> &candidates, int current);

/**
 * A take's curation state from its cuts and labels: the user's work, whether or not its motion can
 * be read right now. A curated take whose source is missing stays curated (its State says
 * *missing*); whether the library can learn from it (its features in memory or in the cache) is
 * isCurated(take)'s question, not this one.
 */
CurationState curationStateOf(const TakeData &data);

/** The summary of a take's values (curation as curationStateOf()). */
TakeSummary summarizeTake(const TakeData &data, bool modified = false);
/** The summary of a document (curation as curationStateOf(), its modified state). */
TakeSummary summarizeTake(const MotionDocument &doc);

} // namespace mocapcut
