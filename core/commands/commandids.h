// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace mocapcut {

/**
 * QUndoCommand::id() values. Only commands that merge need a distinct id;
 * keeping them in one enum avoids two command classes colliding by accident.
 */
enum class CommandId : int {
    InsertCut = 1,
    RemoveCut,
    MoveCut,              ///< merges while a drag lasts
    ConfirmCuts,
    SetClipLabel,
    SetClipExcluded,
    ApplyDetection,
    SetDetectionParams,   ///< merges while a slider moves
    RemoveCutsInRange,
    RestoreCandidate,
    SetBoneMap,
    ApplyProposal,
    SetClipLoop,
    DismissSuggestion,
};

constexpr int commandId(CommandId id) { return static_cast<int>(id); }

} // namespace mocapcut
