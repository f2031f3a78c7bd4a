// SPDX-License-Identifier: GPL-3.0-or-later
#include "applydetectioncommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

ApplyDetectionCommand::ApplyDetectionCommand(EditableTake *doc, std::shared_ptr<const DetectionOutput> output,
                                             QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc), mBefore(doc->cutList()),
      mAfter(doc->cutListWithCandidates(output ? *output : DetectionOutput())),
      mOldOutput(doc->detection()), mNewOutput(std::move(output)),
      mOldProposal(doc->proposal()), mNewProposal(doc->proposalAfter(mAfter, doc->detectionParams().method))
{
    int candidates = 0;
    for (const Cut &c : mAfter.cuts())
        candidates += c.isConfirmed() ? 0 : 1;
    setText(CommandText(QT_TRANSLATE_N_NOOP("Commands", "Detect cuts (%n candidate(s))"), candidates));
}

void ApplyDetectionCommand::redo()
{
    mDoc->doReplaceCuts(mAfter, mNewOutput);
    mDoc->doSetProposal(mNewProposal);
}

void ApplyDetectionCommand::undo()
{
    mDoc->doReplaceCuts(mBefore, mOldOutput);
    mDoc->doSetProposal(mOldProposal);
}

int ApplyDetectionCommand::id() const
{
    return commandId(CommandId::ApplyDetection);
}

} // namespace mocapcut
