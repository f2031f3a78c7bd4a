// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"
#include "model/proposalrecord.h"
#include "model/suggestedlabel.h"

#include "commandtext.h"
#include <memory>

namespace mocapcut {

class EditableTake;

/**
 * The library detector's proposal for a take: its candidates replace the old ones (confirmed
 * cuts, labels and rejected frames kept, as ApplyDetectionCommand), its label suggestions
 * replace the old suggestions, except those the user dismissed for a clip (the dismissals that
 * still hold move to the clip holding most of their frames after the new cuts; see
 * carryDismissals()), the proposal record becomes this proposal (its candidates and the
 * suggestions applied) and the detection method becomes "library". Stores everything
 * before and after, so undo restores exactly what was there; one entry.
 */
class ApplyProposalCommand : public TranslatedCommand {
public:
    ApplyProposalCommand(EditableTake *doc, std::shared_ptr<const DetectionOutput> output, SuggestedLabels suggestions,
                         const DetectionParams &params, bool labelsFromOtherPerformers = false, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    CutList mBeforeCuts;
    CutList mAfterCuts;
    DismissedSuggestions mBeforeDismissed;
    DismissedSuggestions mAfterDismissed;
    std::shared_ptr<const DetectionOutput> mBeforeOutput;
    std::shared_ptr<const DetectionOutput> mAfterOutput;
    SuggestedLabels mBeforeSuggestions;
    SuggestedLabels mAfterSuggestions;
    DetectionParams mBeforeParams;
    DetectionParams mAfterParams;
    ProposalRecord mBeforeProposal;
    ProposalRecord mAfterProposal;
};

} // namespace mocapcut
