// SPDX-License-Identifier: GPL-3.0-or-later
#include "movecutcommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

MoveCutCommand::MoveCutCommand(EditableTake *doc, int fromFrame, int toFrame, int dragId, QUndoCommand *parent)
    : GestureCommand(dragId, parent), mDoc(doc), mFrom(fromFrame), mTo(toFrame)
{
    updateText();
    // A "move" to the same frame changes nothing: QUndoStack::push() drops obsolete commands.
    setObsolete(fromFrame == toFrame);
}

void MoveCutCommand::updateText()
{
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Move cut from frame %1 to %2")).arg(mFrom).arg(mTo));
}

void MoveCutCommand::redo()
{
    const int index = mDoc->indexOfCut(mFrom);
    if (!mHaveOldState) {
        mOldState = mDoc->cut(index).state;
        mOldLoops[0] = mDoc->cutList().clipAttributes(index).loop;
        mOldLoops[1] = mDoc->cutList().clipAttributes(index + 1).loop;
        mHaveOldState = true;
    }
    mDoc->doMoveCut(index, mTo);
    if (mOldState != CutState::Confirmed) {
        mDoc->doSetCutState(index, CutState::Confirmed);
        mRejected = mDoc->doSetRejected(mFrom, true);
    }
}

void MoveCutCommand::undo()
{
    if (mRejected)
        mDoc->doSetRejected(mFrom, false);
    mRejected = false;
    const int index = mDoc->indexOfCut(mTo);
    mDoc->doMoveCut(index, mFrom);
    restoreFittingLoops(index);  // every loop fits where the cut was
    if (mOldState != CutState::Confirmed)
        mDoc->doSetCutState(index, mOldState);
    if (mCancelled)
        setObsolete(true);
}

void MoveCutCommand::restoreFittingLoops(int index)
{
    const CutList &cuts = mDoc->cutList();
    for (int side = 0; side < 2; ++side) {
        const int clip = index + side;
        const LoopRange &old = mOldLoops[side];
        const LoopRange want = old.fitsIn(cuts.clipFirst(clip), cuts.clipLast(clip)) ? old : LoopRange();
        if (cuts.clipAttributes(clip).loop != want)
            mDoc->doSetClipLoop(clip, want);
    }
}

int MoveCutCommand::id() const
{
    return commandId(CommandId::MoveCut);
}

bool MoveCutCommand::continues(const GestureCommand &other) const
{
    return static_cast<const MoveCutCommand &>(other).mFrom == mTo;
}

void MoveCutCommand::continueWith(const GestureCommand &other)
{
    // The other command has already been applied by push(); it moved the cut on from mTo.
    mTo = static_cast<const MoveCutCommand &>(other).mTo;
    updateText();
    // The other step cleared the loops that did not fit where it moved the cut from; judge
    // this entry's loops by where the cut is now.
    restoreFittingLoops(mDoc->indexOfCut(mTo));
    if (mTo == mFrom) {
        // Back where it began: the stack deletes this entry without undo(), so put the
        // state back now or a candidate would stay confirmed with nothing to undo.
        if (mOldState != CutState::Confirmed)
            mDoc->doSetCutState(mDoc->indexOfCut(mFrom), mOldState);
        if (mRejected)
            mDoc->doSetRejected(mFrom, false);
        mRejected = false;
        setObsolete(true);
    }
}

} // namespace mocapcut
