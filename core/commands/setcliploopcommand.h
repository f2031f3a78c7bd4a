// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/clip.h"

#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Sets or clears the loop range of one clip (Make Loop). */
class SetClipLoopCommand : public QUndoCommand {
public:
    SetClipLoopCommand(MotionDocument *doc, int clipIndex, const LoopRange &loop, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    int mClip;
    LoopRange mOld;
    LoopRange mNew;
};

} // namespace mocapcut
