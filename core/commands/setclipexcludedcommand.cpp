// SPDX-License-Identifier: GPL-3.0-or-later
#include "setclipexcludedcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

SetClipExcludedCommand::SetClipExcludedCommand(MotionDocument *doc, int clipIndex, bool excluded, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mClip(clipIndex), mOld(doc->clip(clipIndex).excluded), mNew(excluded)
{
    if (excluded)
        setText(QCoreApplication::translate("Commands", "Exclude clip %1 from export").arg(clipIndex + 1));
    else
        setText(QCoreApplication::translate("Commands", "Include clip %1 in export").arg(clipIndex + 1));
}

void SetClipExcludedCommand::redo()
{
    mDoc->doSetClipExcluded(mClip, mNew);
}

void SetClipExcludedCommand::undo()
{
    mDoc->doSetClipExcluded(mClip, mOld);
}

int SetClipExcludedCommand::id() const
{
    return commandId(CommandId::SetClipExcluded);
}

} // namespace mocapcut
