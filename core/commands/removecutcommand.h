#pragma once

#include "model/cutlist.h"

#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Removes one cut, merging its two clips; undo restores the cut and both clips' labels and flags. */
class RemoveCutCommand : public QUndoCommand {
public:
    /** frame must pass CutList::canRemove(). */
    RemoveCutCommand(MotionDocument *doc, int frame, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    int mFrame;
    CutList::Removed mRemoved;
};

} // namespace mocapcut
