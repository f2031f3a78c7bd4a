// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Sets or clears the "exclude from export" flag of one clip. */
class SetClipExcludedCommand : public QUndoCommand {
public:
    SetClipExcludedCommand(MotionDocument *doc, int clipIndex, bool excluded, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    int mClip;
    bool mOld;
    bool mNew;
};

} // namespace mocapcut
