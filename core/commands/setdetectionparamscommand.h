// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gesturecommand.h"
#include "model/cutlist.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"
#include "model/proposalrecord.h"

#include <memory>
#include <optional>

namespace mocapcut {

class EditableTake;

/**
 * Changes the detection method/parameters and, when given a detector output,
 * replaces the candidates (confirmed cuts kept) and the proposal record in the same
 * entry. With a
 * merge id >= 0, consecutive pushes with the same id merge (a slider drag is one
 * entry) until setCommitted(); undo restores parameters and cuts exactly.
 */
class SetDetectionParamsCommand : public GestureCommand {
public:
    SetDetectionParamsCommand(EditableTake *doc, const DetectionParams &params,
                              std::shared_ptr<const DetectionOutput> output = nullptr, int mergeId = -1,
                              QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

    int mergeId() const { return gestureId(); }

protected:
    void continueWith(const GestureCommand &other) override;

private:
    EditableTake *mDoc;
    DetectionParams mOld;
    DetectionParams mNew;
    std::optional<CutList> mBefore;   ///< set when candidates are replaced
    std::optional<CutList> mAfter;
    std::shared_ptr<const DetectionOutput> mOldOutput;
    std::shared_ptr<const DetectionOutput> mNewOutput;
    ProposalRecord mOldProposal;
    ProposalRecord mNewProposal;
};

} // namespace mocapcut
