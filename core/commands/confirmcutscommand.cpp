// SPDX-License-Identifier: GPL-3.0-or-later
#include "confirmcutscommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

ConfirmCutsCommand::ConfirmCutsCommand(EditableTake *doc, std::vector<int> frames, CutState state, QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc), mFrames(std::move(frames)), mState(state)
{
    const int n = static_cast<int>(mFrames.size());
    if (state == CutState::Confirmed)
        setText(CommandText(QT_TRANSLATE_N_NOOP("Commands", "Confirm %n cut(s)"), n));
    else
        setText(CommandText(QT_TRANSLATE_N_NOOP("Commands", "Mark %n cut(s) as candidates"), n));
}

void ConfirmCutsCommand::redo()
{
    mOldStates.clear();
    mOldStates.reserve(mFrames.size());
    for (int frame : mFrames) {
        const int index = mDoc->indexOfCut(frame);
        mOldStates.push_back(mDoc->cut(index).state);
        if (mDoc->cut(index).state != mState)
            mDoc->doSetCutState(index, mState);
    }
}

void ConfirmCutsCommand::undo()
{
    for (size_t i = mFrames.size(); i-- > 0;) {
        const int index = mDoc->indexOfCut(mFrames[i]);
        if (mDoc->cut(index).state != mOldStates[i])
            mDoc->doSetCutState(index, mOldStates[i]);
    }
}

int ConfirmCutsCommand::id() const
{
    return commandId(CommandId::ConfirmCuts);
}

} // namespace mocapcut
