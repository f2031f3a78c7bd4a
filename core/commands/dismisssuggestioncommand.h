// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/suggestedlabel.h"

#include "commandtext.h"

namespace mocapcut {

class EditableTake;

/**
 * Dismisses one label suggestion of the library detector: the suggestion is removed from the
 * take (so its clip shows none and Accept All skips it) and the take remembers it was dismissed
 * for the clip (a renewal of the proposals does not suggest it there again); undo puts the
 * suggestion back where it was and forgets the dismissal.
 */
class DismissSuggestionCommand : public TranslatedCommand {
public:
    /** suggestion must be one of doc's suggestions, the one shown for clipIndex. */
    DismissSuggestionCommand(EditableTake *doc, int clipIndex, const SuggestedLabel &suggestion, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    EditableTake *mDoc;
    SuggestedLabels mBefore;
    SuggestedLabels mAfter;
    DismissedSuggestions mDismissedBefore;
    DismissedSuggestions mDismissedAfter;
};

} // namespace mocapcut
