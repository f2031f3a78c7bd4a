// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/clip.h"
#include "model/cut.h"

#include "commandtext.h"

namespace mocapcut {

class EditableTake;

/**
 * Forgets that the user rejected the candidate at a frame and proposes a cut there
 * again (with the evidence of the last detection when it still finds one there).
 * Undo rejects the frame again and removes the restored candidate.
 */
class RestoreCandidateCommand : public TranslatedCommand {
public:
    /** frame must be one of the take's rejected frames (CutList::rejectedFrames()). */
    RestoreCandidateCommand(EditableTake *doc, int frame, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    Cut mCut;
    bool mInsert = false; ///< no cut on the frame: a candidate is inserted
    ClipAttributes mSplit;  ///< the attributes of the clip the candidate splits (undo restores them)
    bool mHaveSplit = false;
};

} // namespace mocapcut
