#include "movecutcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

MoveCutCommand::MoveCutCommand(MotionDocument *doc, int fromFrame, int toFrame, int dragId, QUndoCommand *parent)
    : GestureCommand(dragId, parent), mDoc(doc), mFrom(fromFrame), mTo(toFrame)
{
    updateText();
    // A "move" to the same frame changes nothing: QUndoStack::push() drops obsolete commands.
    setObsolete(fromFrame == toFrame);
}

void MoveCutCommand::updateText()
{
    setText(QCoreApplication::translate("Commands", "Move cut from frame %1 to %2").arg(mFrom).arg(mTo));
}

void MoveCutCommand::redo()
{
    const int index = mDoc->indexOfCut(mFrom);
    if (!mHaveOldState) {
        mOldState = mDoc->cut(index).state;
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
    if (mOldState != CutState::Confirmed)
        mDoc->doSetCutState(index, mOldState);
    if (mCancelled)
        setObsolete(true);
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
