// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/suggestedlabel.h"

#include <QUndoCommand>

namespace mocapcut {

class EditableTake;

/**
 * Dismisses one label suggestion of the library detector: the suggestion is removed from the
 * take (so its clip shows none and Accept All skips it); undo puts it back where it was.
 */
class DismissSuggestionCommand : public QUndoCommand {
public:
    /** suggestion must be one of doc's suggestions. */
    DismissSuggestionCommand(EditableTake *doc, const SuggestedLabel &suggestion, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    SuggestedLabels mBefore;
    SuggestedLabels mAfter;
};

} // namespace mocapcut
