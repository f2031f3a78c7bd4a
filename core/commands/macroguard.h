#pragma once

#include <QString>
#include <QUndoStack>

namespace mocapcut {

/**
 * RAII wrapper around QUndoStack::beginMacro()/endMacro(): every command pushed
 * while the guard lives becomes one undo entry, and the macro is closed on every
 * return path. An empty macro (nothing pushed) still leaves an entry, so callers
 * validate before opening one.
 */
class MacroGuard {
public:
    MacroGuard(QUndoStack *stack, const QString &text)
        : mStack(stack)
    {
        mStack->beginMacro(text);
    }
    ~MacroGuard() { mStack->endMacro(); }
    MacroGuard(const MacroGuard &) = delete;
    MacroGuard &operator=(const MacroGuard &) = delete;

private:
    QUndoStack *mStack;
};

} // namespace mocapcut
