// SPDX-License-Identifier: GPL-3.0-or-later
#include "setcliplabelcommand.h"

#include "commandids.h"
#include "document/motiondocument.h"

#include <QCoreApplication>

namespace mocapcut {

SetClipLabelCommand::SetClipLabelCommand(MotionDocument *doc, int clipIndex, const QString &label, QUndoCommand *parent)
    : QUndoCommand(parent), mDoc(doc), mClip(clipIndex), mOld(doc->clip(clipIndex).label), mNew(label)
{
    if (label.isEmpty())
        setText(QCoreApplication::translate("Commands", "Clear label of clip %1").arg(clipIndex + 1));
    else
        setText(QCoreApplication::translate("Commands", "Label clip %1 \u201c%2\u201d").arg(clipIndex + 1).arg(label));
}

void SetClipLabelCommand::redo()
{
    mDoc->doSetClipLabel(mClip, mNew);
}

void SetClipLabelCommand::undo()
{
    mDoc->doSetClipLabel(mClip, mOld);
}

int SetClipLabelCommand::id() const
{
    return commandId(CommandId::SetClipLabel);
}

} // namespace mocapcut
