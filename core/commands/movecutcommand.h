// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gesturecommand.h"
#include "model/clip.h"
#include "model/cut.h"

namespace mocapcut {

class EditableTake;

/**
 * Moves a cut between its neighbours; the cut becomes confirmed. With a drag
 * id >= 0, pushes with the same id merge into this entry until setCommitted();
 * when the merged move ends where it began the entry becomes obsolete and
 * QUndoStack drops it. cancel() + QUndoStack::undo() restores the start and
 * drops the entry too (Escape during a drag). Dragging a proposed cut away rejects
 * the frame it was proposed at, so a re-detection does not propose it again.
 *
 * A loop range of the clips beside the cut that no longer lies inside its clip is cleared
 * (CutList::move()) in this entry. While a drag merges, the entry keeps the two clips' loop
 * ranges from its start and puts back each one that fits again, so the outcome depends only
 * on where the cut ends; undo restores them.
 */
class MoveCutCommand : public GestureCommand {
public:
    /** fromFrame must hold a cut and toFrame pass CutList::canMove(). */
    MoveCutCommand(EditableTake *doc, int fromFrame, int toFrame, int dragId = -1,
                   QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

    int dragId() const { return gestureId(); }
    int fromFrame() const { return mFrom; }
    int toFrame() const { return mTo; }
    /** The next undo() makes this command obsolete, so the stack deletes it. */
    void cancel() { mCancelled = true; }

protected:
    bool continues(const GestureCommand &other) const override;
    void continueWith(const GestureCommand &other) override;

private:
    void updateText();
    /** Clips index and index + 1 get the loops they had at the start that fit their frames now. */
    void restoreFittingLoops(int index);

    EditableTake *mDoc;
    int mFrom;
    int mTo;
    CutState mOldState = CutState::Confirmed;
    bool mCancelled = false;
    bool mHaveOldState = false;
    LoopRange mOldLoops[2];  ///< the loop ranges of the clips left and right of the cut before the move
    bool mRejected = false; ///< redo() added mFrom to the rejected frames
};

} // namespace mocapcut
