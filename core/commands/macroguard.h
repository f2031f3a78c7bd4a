// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commandtext.h"

#include <QUndoCommand>
#include <QUndoStack>

namespace mocapcut {

/**
 * RAII wrapper around QUndoStack::beginMacro()/endMacro(): every command pushed
 * while the guard lives becomes one undo entry, and the macro is closed on every
 * return path. A macro in which nothing was pushed (every edit was refused) is
 * taken off the stack again, so a request that changed nothing leaves no entry and
 * keeps the stack's clean state.
 *
 * The macro QUndoStack makes is a plain QUndoCommand; its first child, a MacroTextCommand,
 * keeps the CommandText so that retranslateCommands() can translate the entry again.
 */
class MacroGuard {
public:
    MacroGuard(QUndoStack *stack, const CommandText &text)
        : mStack(stack)
        , mCountBefore(stack->count())
    {
        mStack->beginMacro(text.toString());
        // A top-level macro is on the stack from beginMacro() on; a nested one is a
        // child of the enclosing macro and is the enclosing guard's business.
        mTopLevel = mStack->count() == mCountBefore + 1;
        mStack->push(new MacroTextCommand(text));
    }
    ~MacroGuard()
    {
        mStack->endMacro();
        if (!mTopLevel)
            return;
        const QUndoCommand *macro = mStack->command(mStack->index() - 1);
        if (!macro || macro->childCount() > 1)
            return;
        // undo() of an empty macro changes nothing; pushing an obsolete command then
        // drops the undone entry above the index without adding one.
        mStack->undo();
        auto *nothing = new QUndoCommand;
        nothing->setObsolete(true);
        mStack->push(nothing);
    }
    MacroGuard(const MacroGuard &) = delete;
    MacroGuard &operator=(const MacroGuard &) = delete;

private:
    QUndoStack *mStack;
    int mCountBefore;
    bool mTopLevel = false;
};

} // namespace mocapcut
