// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/clip.h"
#include "model/cut.h"

#include "commandtext.h"

namespace mocapcut {

class EditableTake;

/**
 * Inserts one cut, splitting the clip it falls into (both halves keep the label; a loop range
 * stays with the half holding it, and is cleared when the cut falls inside it). Undo gives the
 * clip back exactly as it was, loop range included.
 * "Split clip" is the same edit offered from the clip list: split() gives it that name.
 */
class InsertCutCommand : public TranslatedCommand {
public:
    /** cut.frame must pass CutList::canInsert(). */
    InsertCutCommand(EditableTake *doc, const Cut &cut, QUndoCommand *parent = nullptr);
    /** A confirmed cut at frame, named "Split clip N at frame F" in the undo history. */
    static InsertCutCommand *split(EditableTake *doc, int frame);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    Cut mCut;
    ClipAttributes mSplit;  ///< the attributes of the clip the cut splits, before it
    bool mHaveSplit = false;
};

} // namespace mocapcut
