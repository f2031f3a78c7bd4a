// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QUndoCommand>

namespace mocapcut {

class MotionDocument;

/** Changes the label of one clip. */
class SetClipLabelCommand : public QUndoCommand {
public:
    SetClipLabelCommand(MotionDocument *doc, int clipIndex, const QString &label, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;

private:
    MotionDocument *mDoc;
    int mClip;
    QString mOld;
    QString mNew;
};

} // namespace mocapcut
