#pragma once

#include "model/cut.h"

#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Inserts one cut (splitting the clip it falls into; both halves keep the label). */
class InsertCutCommand : public QUndoCommand {
public:
    /** cut.frame must pass CutList::canInsert(). */
    InsertCutCommand(MotionDocument *doc, const Cut &cut, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    Cut mCut;
};

} // namespace mocapcut
