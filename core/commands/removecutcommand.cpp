// SPDX-License-Identifier: GPL-3.0-or-later
#include "removecutcommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

RemoveCutCommand::RemoveCutCommand(EditableTake *doc, int frame, QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc), mFrame(frame)
{
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Remove cut at frame %1")).arg(frame));
}

void RemoveCutCommand::redo()
{
    const int index = mDoc->indexOfCut(mFrame);
    const bool proposed = !mDoc->cut(index).isConfirmed();
    mRemoved = mDoc->doRemoveCut(index);
    mRejected = proposed && mDoc->doSetRejected(mFrame, true);
}

void RemoveCutCommand::undo()
{
    if (mRejected)
        mDoc->doSetRejected(mFrame, false);
    mDoc->doRestoreCut(mRemoved);
}

int RemoveCutCommand::id() const
{
    return commandId(CommandId::RemoveCut);
}

} // namespace mocapcut
