// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commandids.h"
#include "commandtext.h"
#include "model/clip.h"

#include <QString>
#include <utility>

namespace mocapcut {

class EditableTake;

/**
 * Sets one value of one clip (its label, its export flag, its loop range). The commands differ
 * only in which value they read and write and in their undo text, so one template does the
 * work, after Tiled's ChangeValue<Object, Value>; a Field says the rest:
 *
 *     struct Field {
 *         using Value = ...;
 *         static constexpr CommandId id = ...;
 *         static Value get(const EditableTake &doc, int clipIndex);
 *         static void set(EditableTake &doc, int clipIndex, const Value &value); // emits the signals
 *         static CommandText text(int clipIndex, const Value &value);             // the undo text
 *     };
 *
 * The old value is read when the command is made. These commands do not merge: each change of
 * a clip is its own undo entry (id() is distinct so that no other command merges with them).
 */
template<typename Field>
class SetClipValueCommand : public TranslatedCommand {
public:
    using Value = typename Field::Value;

    SetClipValueCommand(EditableTake *doc, int clipIndex, Value value, QUndoCommand *parent = nullptr)
        : TranslatedCommand(parent), mDoc(doc), mClip(clipIndex),
          mOld(Field::get(*doc, clipIndex)), mNew(std::move(value))
    {
        setText(Field::text(clipIndex, mNew));
    }

    void redo() override { Field::set(*mDoc, mClip, mNew); }
    void undo() override { Field::set(*mDoc, mClip, mOld); }
    int id() const override { return commandId(Field::id); }

private:
    EditableTake *mDoc;
    int mClip;
    Value mOld;
    Value mNew;
};

/** A clip's label (empty clears it). */
struct ClipLabelField {
    using Value = QString;
    static constexpr CommandId id = CommandId::SetClipLabel;
    static Value get(const EditableTake &doc, int clipIndex);
    static void set(EditableTake &doc, int clipIndex, const Value &label);
    static CommandText text(int clipIndex, const Value &label);
};

/** A clip's "exclude from export" flag. */
struct ClipExcludedField {
    using Value = bool;
    static constexpr CommandId id = CommandId::SetClipExcluded;
    static Value get(const EditableTake &doc, int clipIndex);
    static void set(EditableTake &doc, int clipIndex, const Value &excluded);
    static CommandText text(int clipIndex, const Value &excluded);
};

/** A clip's loop range (Make Loop; an unset range clears it). */
struct ClipLoopField {
    using Value = LoopRange;
    static constexpr CommandId id = CommandId::SetClipLoop;
    static Value get(const EditableTake &doc, int clipIndex);
    static void set(EditableTake &doc, int clipIndex, const Value &loop);
    static CommandText text(int clipIndex, const Value &loop);
};

using SetClipLabelCommand = SetClipValueCommand<ClipLabelField>;
using SetClipExcludedCommand = SetClipValueCommand<ClipExcludedField>;
using SetClipLoopCommand = SetClipValueCommand<ClipLoopField>;

} // namespace mocapcut
