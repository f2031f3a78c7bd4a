// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cut.h"

#include "commandtext.h"
#include <vector>

namespace mocapcut {

class EditableTake;

/** Sets the state of several cuts (accepting candidates, or turning cuts back into candidates). */
class ConfirmCutsCommand : public TranslatedCommand {
public:
    /** Every frame must hold a cut. */
    ConfirmCutsCommand(EditableTake *doc, std::vector<int> frames, CutState state = CutState::Confirmed,
                       QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    std::vector<int> mFrames;
    std::vector<CutState> mOldStates;
    CutState mState;
};

} // namespace mocapcut
