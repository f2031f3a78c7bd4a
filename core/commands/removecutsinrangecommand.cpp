// SPDX-License-Identifier: GPL-3.0-or-later
#include "removecutsinrangecommand.h"

#include "commandids.h"
#include "editabletake.h"
#include "removecutcommand.h"

#include <QCoreApplication>

namespace mocapcut {

RemoveCutsInRangeCommand::RemoveCutsInRangeCommand(EditableTake *doc, int first, int last, QUndoCommand *parent)
    : TranslatedCommand(parent)
{
    const CutList &cuts = doc->cutList();
    const int begin = cuts.lowerBound(first);
    const int end = cuts.lowerBound(last + 1);
    // Highest first: each removal merges into the left clip, which is never one still to be removed.
    for (int i = end - 1; i >= begin; --i)
        new RemoveCutCommand(doc, cuts.cut(i).frame, this);
    setText(CommandText(QT_TRANSLATE_N_NOOP("Commands", "Remove %n cut(s) between frames %1 and %2"), end - begin)
                .arg(first)
                .arg(last));
}

int RemoveCutsInRangeCommand::id() const
{
    return commandId(CommandId::RemoveCutsInRange);
}

} // namespace mocapcut
