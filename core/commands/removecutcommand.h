// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"

#include "commandtext.h"

namespace mocapcut {

class EditableTake;

/**
 * Removes one cut, merging its two clips; undo restores the cut and both clips' labels
 * and flags. Removing a proposed cut also rejects its frame (see MotionDocument).
 */
class RemoveCutCommand : public TranslatedCommand {
public:
    /** frame must pass CutList::canRemove(). */
    RemoveCutCommand(EditableTake *doc, int frame, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    int mFrame;
    CutList::Removed mRemoved;
    bool mRejected = false; ///< redo() added mFrame to the rejected frames
};

} // namespace mocapcut
