// SPDX-License-Identifier: GPL-3.0-or-later
#include "restorecandidatecommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

RestoreCandidateCommand::RestoreCandidateCommand(EditableTake *doc, int frame, QUndoCommand *parent)
    : TranslatedCommand(parent), mDoc(doc)
{
    mCut.frame = frame;
    mCut.state = CutState::Candidate;
    mCut.evidence.frame = frame;
    if (const auto &detection = doc->detection()) {
        for (const Candidate &c : detection->candidates)
            if (c.frame == frame)
                mCut.evidence = c;
    }
    mInsert = doc->cutList().canInsert(frame).isEmpty();
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Restore rejected cut at frame %1")).arg(frame));
}

void RestoreCandidateCommand::redo()
{
    mDoc->doSetRejected(mCut.frame, false);
    if (mInsert) {
        if (!mHaveSplit) {
            mSplit = mDoc->cutList().clipAttributes(mDoc->clipAt(mCut.frame));
            mHaveSplit = true;
        }
        mDoc->doInsertCut(mCut);
    }
}

void RestoreCandidateCommand::undo()
{
    if (mInsert)
        mDoc->doRemoveCut(mDoc->indexOfCut(mCut.frame), &mSplit);
    mDoc->doSetRejected(mCut.frame, true);
}

int RestoreCandidateCommand::id() const
{
    return commandId(CommandId::RestoreCandidate);
}

} // namespace mocapcut
