// SPDX-License-Identifier: GPL-3.0-or-later
#include "dismisssuggestioncommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>
#include <algorithm>

namespace mocapcut {

DismissSuggestionCommand::DismissSuggestionCommand(EditableTake *doc, int clipIndex, const SuggestedLabel &suggestion,
                                                   QUndoCommand *parent)
    : TranslatedCommand(parent)
    , mDoc(doc)
    , mBefore(doc->suggestions())
    , mAfter(doc->suggestions())
    , mDismissedBefore(doc->dismissedSuggestions())
    , mDismissedAfter(doc->dismissedSuggestions())
{
    mAfter.erase(std::remove(mAfter.begin(), mAfter.end(), suggestion), mAfter.end());
    const Clip clip = doc->clip(clipIndex);
    addDismissal(mDismissedAfter, {clip.first, clip.last, suggestion.label});
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Dismiss suggested label \u201c%1\u201d")).arg(suggestion.label));
}

void DismissSuggestionCommand::redo()
{
    mDoc->doSetDismissedSuggestions(mDismissedAfter);
    mDoc->doSetSuggestions(mAfter);
}

void DismissSuggestionCommand::undo()
{
    mDoc->doSetDismissedSuggestions(mDismissedBefore);
    mDoc->doSetSuggestions(mBefore);
}

int DismissSuggestionCommand::id() const
{
    return commandId(CommandId::DismissSuggestion);
}

} // namespace mocapcut
