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
    QString text = QCoreApplication::translate("Commands", mSource, nullptr, mN);
    for (const QString &a : mArgs)
        text = text.arg(a);
    return text;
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
