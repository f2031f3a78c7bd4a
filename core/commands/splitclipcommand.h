#pragma once

#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Splits the clip containing frame by a confirmed cut at frame; both halves keep the label. */
class SplitClipCommand : public QUndoCommand {
public:
    /** frame must pass CutList::canInsert(). */
    SplitClipCommand(MotionDocument *doc, int frame, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    int mFrame;
};

} // namespace mocapcut
