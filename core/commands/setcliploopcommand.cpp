// SPDX-License-Identifier: GPL-3.0-or-later
#include "setcliploopcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

SetClipLoopCommand::SetClipLoopCommand(MotionDocument *doc, int clipIndex, const LoopRange &loop, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mClip(clipIndex), mOld(doc->clip(clipIndex).loop), mNew(loop)
{
    if (loop.isSet())
        setText(QCoreApplication::translate("Commands", "Loop clip %1 over frames %2-%3").arg(clipIndex + 1).arg(loop.first).arg(loop.last));
    else
        setText(QCoreApplication::translate("Commands", "Clear the loop of clip %1").arg(clipIndex + 1));
}

void SetClipLoopCommand::redo()
{
    mDoc->doSetClipLoop(mClip, mNew);
}

void SetClipLoopCommand::undo()
{
    mDoc->doSetClipLoop(mClip, mOld);
}

int SetClipLoopCommand::id() const
{
    return commandId(CommandId::SetClipLoop);
}

} // namespace mocapcut
