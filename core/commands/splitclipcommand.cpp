#include "splitclipcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

SplitClipCommand::SplitClipCommand(MotionDocument *doc, int frame, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mFrame(frame)
{
    setText(QCoreApplication::translate("Commands", "Split clip %1 at frame %2").arg(doc->clipAt(frame) + 1).arg(frame));
}

void SplitClipCommand::redo()
{
    Cut cut;
    cut.frame = mFrame;
    cut.state = CutState::Confirmed;
    mDoc->doInsertCut(cut);
}

void SplitClipCommand::undo()
{
    mDoc->doRemoveCut(mDoc->indexOfCut(mFrame));
}

int SplitClipCommand::id() const
{
    return commandId(CommandId::SplitClip);
}

} // namespace mocapcut
