// SPDX-License-Identifier: GPL-3.0-or-later
#include "commandtext.h"

#include <QCoreApplication>
#include <QUndoStack>

namespace mocapcut {

CommandText &CommandText::arg(const QString &value)
{
    mArgs.append(value);
    return *this;
}

QString CommandText::toString() const
{
    if (!mSource)
        return {};
    const QString text = QCoreApplication::translate("Commands", mSource, nullptr, mN);
    // QString's multi-argument arg() fills every marker in one pass; a chain of arg() calls
    // would fill a marker that an earlier value brought in.
    switch (mArgs.size()) {
    case 0:
        return text;
    case 1:
        return text.arg(mArgs[0]);
    case 2:
        return text.arg(mArgs[0], mArgs[1]);
    case 3:
        return text.arg(mArgs[0], mArgs[1], mArgs[2]);
    default:
        Q_ASSERT(mArgs.size() == 4); // no undo text has more
        return text.arg(mArgs[0], mArgs[1], mArgs[2], mArgs[3]);
    }
}

void retranslateCommands(QUndoStack *stack)
{
    for (int i = 0; i < stack->count(); ++i) {
        // The stack owns its commands as non-const objects; it hands them out as const only
        // so that views cannot change them behind its back.
        auto *command = const_cast<QUndoCommand *>(stack->command(i));
        if (auto *translated = dynamic_cast<TranslatedCommand *>(command)) {
            translated->retranslate();
        } else if (command->childCount() > 0) {
            if (const auto *macro = dynamic_cast<const MacroTextCommand *>(command->child(0)))
                command->setText(macro->commandText().toString());
        }
    }
}

} // namespace mocapcut
