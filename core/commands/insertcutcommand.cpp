#include "insertcutcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

InsertCutCommand::InsertCutCommand(MotionDocument *doc, const Cut &cut, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mCut(cut)
{
    setText(QCoreApplication::translate("Commands", "Insert cut at frame %1").arg(cut.frame));
}

InsertCutCommand *InsertCutCommand::split(MotionDocument *doc, int frame)
{
    Cut cut;
    cut.frame = frame;
    cut.state = CutState::Confirmed;
    auto *cmd = new InsertCutCommand(doc, cut);
    cmd->setText(QCoreApplication::translate("Commands", "Split clip %1 at frame %2").arg(doc->clipAt(frame) + 1).arg(frame));
    return cmd;
}

void InsertCutCommand::redo()
{
    mDoc->doInsertCut(mCut);
}

void InsertCutCommand::undo()
{
    // The merge on remove may have changed the left clip's label only if the halves differ;
    // after an insert both halves are copies, so removing gives back the original attributes.
    mDoc->doRemoveCut(mDoc->indexOfCut(mCut.frame));
}

int InsertCutCommand::id() const
{
    return commandId(CommandId::InsertCut);
}

} // namespace mocapcut
