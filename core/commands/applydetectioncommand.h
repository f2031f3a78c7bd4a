// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/featuresignal.h"
#include "model/proposalrecord.h"

#include "commandtext.h"
#include <memory>

namespace mocapcut {

class EditableTake;

/**
 * Replaces the candidates with a detector's output and keeps the confirmed cuts.
 * Stores the whole cut list before and after (labels and flags included), and the
 * proposal record, so undo restores exactly what was there; one entry however many
 * cuts change.
 */
class ApplyDetectionCommand : public TranslatedCommand {
public:
    ApplyDetectionCommand(EditableTake *doc, std::shared_ptr<const DetectionOutput> output,
                          QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

    const CutList &before() const { return mBefore; }
    const CutList &after() const { return mAfter; }

private:
    EditableTake *mDoc;
    CutList mBefore;
    CutList mAfter;
    std::shared_ptr<const DetectionOutput> mOldOutput;
    std::shared_ptr<const DetectionOutput> mNewOutput;
    ProposalRecord mOldProposal;
    ProposalRecord mNewProposal;
};

} // namespace mocapcut
