// SPDX-License-Identifier: GPL-3.0-or-later
#include "insertcutcommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

InsertCutCommand::InsertCutCommand(EditableTake *doc, const Cut &cut, QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc), mCut(cut)
{
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Insert cut at frame %1")).arg(cut.frame));
}

InsertCutCommand *InsertCutCommand::split(EditableTake *doc, int frame)
{
    Cut cut;
    cut.frame = frame;
    cut.state = CutState::Confirmed;
    auto *cmd = new InsertCutCommand(doc, cut);
    cmd->setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Split clip %1 at frame %2")).arg(doc->clipAt(frame) + 1).arg(frame));
    return cmd;
}

void InsertCutCommand::redo()
{
    if (!mHaveSplit) {
        mSplit = mDoc->cutList().clipAttributes(mDoc->clipAt(mCut.frame));
        mHaveSplit = true;
    }
    mDoc->doInsertCut(mCut);
}

void InsertCutCommand::undo()
{
    // Removing the cut merges by CutList::remove()'s rule, which cannot bring back a loop range
    // the cut cleared: the clip gets its own attributes back.
    mDoc->doRemoveCut(mDoc->indexOfCut(mCut.frame), &mSplit);
}

int InsertCutCommand::id() const
{
    return commandId(CommandId::InsertCut);
}

} // namespace mocapcut
