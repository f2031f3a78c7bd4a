// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>
#include <QUndoCommand>

class QUndoStack;

namespace mocapcut {

/**
 * An undo text kept as its source text (context "Commands") and arguments rather than as the
 * words of the language it was made in, so the history and the Undo/Redo actions can show it in
 * the language the user switches to later. Mark the source with
 * QT_TRANSLATE_NOOP("Commands", "…") or QT_TRANSLATE_N_NOOP("Commands", "…%n…") so lupdate
 * finds it:
 *
 *     CommandText(QT_TRANSLATE_NOOP("Commands", "Remove cut at frame %1")).arg(frame)
 */
class CommandText {
public:
    CommandText() = default;
    /** n >= 0 picks the plural form of a "%n" source. */
    explicit CommandText(const char *source, int n = -1)
        : mSource(source)
        , mN(n)
    {
    }
    /**
     * The value of the next marker: the first call fills %1, the second %2, and so on. They are
     * filled in one pass, so a value holding "%2" (a user's label) stays as typed.
     */
    CommandText &arg(const QString &value);
    CommandText &arg(int value) { return arg(QString::number(value)); }

    bool isEmpty() const { return mSource == nullptr; }
    /** In the language installed now. */
    QString toString() const;

private:
    const char *mSource = nullptr;
    int mN = -1;
    QStringList mArgs;
};

/** An undo command whose text is a CommandText, translated again by retranslateCommands(). */
class TranslatedCommand : public QUndoCommand {
public:
    void setText(const CommandText &text)
    {
        mText = text;
        QUndoCommand::setText(text.toString());
    }
    void retranslate()
    {
        if (!mText.isEmpty())
            QUndoCommand::setText(mText.toString());
    }

protected:
    explicit TranslatedCommand(QUndoCommand *parent = nullptr)
        : QUndoCommand(parent)
    {
    }

private:
    CommandText mText;
};

/**
 * The first child of a macro a MacroGuard opened: does nothing, keeps the macro's text so that
 * retranslateCommands() can translate it again (QUndoStack makes macros as plain QUndoCommands).
 */
class MacroTextCommand : public QUndoCommand {
public:
    explicit MacroTextCommand(const CommandText &text)
        : mText(text)
    {
    }
    void redo() override {}
    void undo() override {}
    const CommandText &commandText() const { return mText; }

private:
    CommandText mText;
};

/**
 * Translates the text of every entry of the stack again, in the language installed now: the
 * TranslatedCommands and the macros a MacroGuard opened. Call it on QEvent::LanguageChange before
 * the stack's texts are shown (QUndoView reads them from the stack when it paints).
 */
void retranslateCommands(QUndoStack *stack);

} // namespace mocapcut
