// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commandtext.h"

namespace mocapcut {

class EditableTake;

/**
 * Removes every cut with first <= frame <= last as one entry: a compound of one
 * RemoveCutCommand child per cut (QUndoCommand runs children in order on redo
 * and in reverse on undo), so labels come back exactly.
 */
class RemoveCutsInRangeCommand : public TranslatedCommand {
public:
    RemoveCutsInRangeCommand(EditableTake *doc, int first, int last, QUndoCommand *parent = nullptr);
    int id() const override;
    /** How many cuts it removes (0 means there is nothing to push). */
    int removedCount() const { return childCount(); }
};

} // namespace mocapcut
