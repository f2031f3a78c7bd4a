// SPDX-License-Identifier: GPL-3.0-or-later
#include "applyproposalcommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

ApplyProposalCommand::ApplyProposalCommand(EditableTake *doc, std::shared_ptr<const DetectionOutput> output,
                                           SuggestedLabels suggestions, const DetectionParams &params, bool labelsFromOtherPerformers,
                                           QUndoCommand *parent)
    : TranslatedCommand(parent)
    , mDoc(doc)
    , mBeforeCuts(doc->cutList())
    , mAfterCuts(doc->cutListWithCandidates(output ? *output : DetectionOutput(), params))
    , mBeforeDismissed(doc->dismissedSuggestions())
    , mAfterDismissed(carryDismissals(mBeforeDismissed, mBeforeCuts, mAfterCuts))
    , mBeforeOutput(doc->detection())
    , mAfterOutput(std::move(output))
    , mBeforeSuggestions(doc->suggestions())
    , mAfterSuggestions(withoutDismissed(std::move(suggestions), mAfterDismissed, mAfterCuts))
    , mBeforeParams(doc->detectionParams())
    , mAfterParams(params)
    , mBeforeProposal(doc->proposal())
    , mAfterProposal(ProposalRecord::ofCandidates(params.method, mAfterCuts, mAfterSuggestions, doc->frameTime()))
{
    mAfterProposal.labelsFromOtherPerformers = labelsFromOtherPerformers && !mAfterSuggestions.empty();
    int candidates = 0;
    for (const Cut &c : mAfterCuts.cuts())
        candidates += c.isConfirmed() ? 0 : 1;
    setText(CommandText(QT_TRANSLATE_N_NOOP("Commands", "Learn from this project (%n candidate(s))"), candidates));
}

void ApplyProposalCommand::redo()
{
    mDoc->doSetDismissedSuggestions(mAfterDismissed);
    mDoc->doApplyProposal(mAfterCuts, mAfterOutput, mAfterParams, mAfterSuggestions);
    mDoc->doSetProposal(mAfterProposal);
}

void ApplyProposalCommand::undo()
{
    mDoc->doSetDismissedSuggestions(mBeforeDismissed);
    mDoc->doApplyProposal(mBeforeCuts, mBeforeOutput, mBeforeParams, mBeforeSuggestions);
    mDoc->doSetProposal(mBeforeProposal);
}

int ApplyProposalCommand::id() const
{
    return commandId(CommandId::ApplyProposal);
}

} // namespace mocapcut
