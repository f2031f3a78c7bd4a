#include "removecutcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

RemoveCutCommand::RemoveCutCommand(MotionDocument *doc, int frame, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mFrame(frame)
{
    setText(QCoreApplication::translate("Commands", "Remove cut at frame %1").arg(frame));
}

void RemoveCutCommand::redo()
{
    mRemoved = mDoc->doRemoveCut(mDoc->indexOfCut(mFrame));
}

void RemoveCutCommand::undo()
{
    mDoc->doRestoreCut(mRemoved);
}

int RemoveCutCommand::id() const
{
    return commandId(CommandId::RemoveCut);
}

} // namespace mocapcut
