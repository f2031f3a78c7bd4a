// SPDX-License-Identifier: GPL-3.0-or-later
#include "setbonemapcommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

SetBoneMapCommand::SetBoneMapCommand(EditableTake *doc, BoneMapState before, BoneMapState after, QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc), mBefore(std::move(before)), mAfter(std::move(after))
{
    setText(CommandText(mAfter.override ? QT_TRANSLATE_NOOP("Commands", "Map bones by hand")
                                        : QT_TRANSLATE_NOOP("Commands", "Map bones automatically")));
}

void SetBoneMapCommand::redo()
{
    mDoc->doSetBoneMap(mAfter);
}

void SetBoneMapCommand::undo()
{
    mDoc->doSetBoneMap(mBefore);
}

int SetBoneMapCommand::id() const
{
    return commandId(CommandId::SetBoneMap);
}

} // namespace mocapcut
