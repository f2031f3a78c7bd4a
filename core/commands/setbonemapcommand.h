// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/featuresignal.h"
#include "model/takedata.h"

#include "commandtext.h"
#include <memory>
#include <optional>

namespace mocapcut {

class EditableTake;

/** What a take's features are under one bone map: computed before the push, swapped in by redo/undo. */
struct BoneMapState {
    std::optional<BoneMapNames> override;              ///< nullopt = the automatic map
    std::shared_ptr<const FeatureSignal> features;
    QString featureMessage;
    std::shared_ptr<const DetectionOutput> detection;
    CutList cuts;                                      ///< confirmed cuts kept, candidates from detection
    ProposalRecord proposal;                           ///< what the detection on these features proposed
};

/**
 * Maps the feature bones to other joints (or back to the automatic map): features,
 * chart signal, candidates and the proposal record follow; confirmed cuts and labels stay. Undo restores
 * the previous map and everything computed from it exactly.
 */
class SetBoneMapCommand : public TranslatedCommand {
public:
    SetBoneMapCommand(EditableTake *doc, BoneMapState before, BoneMapState after, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    BoneMapState mBefore;
    BoneMapState mAfter;
};

} // namespace mocapcut
