// SPDX-License-Identifier: GPL-3.0-or-later
#include "setdetectionparamscommand.h"

#include "commandids.h"
#include "editabletake.h"

#include <QCoreApplication>

namespace mocapcut {

SetDetectionParamsCommand::SetDetectionParamsCommand(EditableTake *doc, const DetectionParams &params,
                                                     std::shared_ptr<const DetectionOutput> output, int mergeId,
                                                     QUndoCommand *parent)
    : GestureCommand(mergeId, parent), mDoc(doc), mOld(doc->detectionParams()), mNew(params),
      mOldOutput(doc->detection()), mNewOutput(std::move(output)), mOldProposal(doc->proposal()), mNewProposal(doc->proposal())
{
    if (mNewOutput) {
        mBefore = doc->cutList();
        mAfter = doc->cutListWithCandidates(*mNewOutput, params);
        mNewProposal = doc->proposalAfter(*mAfter, params.method);
    }
    setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Change detection parameters")));
}

void SetDetectionParamsCommand::redo()
{
    mDoc->doSetDetectionParams(mNew);
    if (mAfter)
        mDoc->doReplaceCuts(*mAfter, mNewOutput);
    mDoc->doSetProposal(mNewProposal);
}

void SetDetectionParamsCommand::undo()
{
    if (mBefore)
        mDoc->doReplaceCuts(*mBefore, mOldOutput);
    mDoc->doSetProposal(mOldProposal);
    mDoc->doSetDetectionParams(mOld);
}

int SetDetectionParamsCommand::id() const
{
    return commandId(CommandId::SetDetectionParams);
}

void SetDetectionParamsCommand::continueWith(const GestureCommand &other)
{
    const auto *o = static_cast<const SetDetectionParamsCommand *>(&other);
    // other is already applied; this entry now spans from our start to its end.
    mNew = o->mNew;
    if (o->mAfter) {
        if (!mBefore) {
            mBefore = o->mBefore;
            mOldOutput = o->mOldOutput;
        }
        mAfter = o->mAfter;
        mNewOutput = o->mNewOutput;
    }
    mNewProposal = o->mNewProposal;
    if (mNew == mOld && (!mAfter || *mAfter == *mBefore)) {
        // Nothing changed overall; the stack deletes the entry without undo(), so the
        // detection output the chart shows and the proposal record must go back too.
        if (mAfter)
            mDoc->doReplaceCuts(*mBefore, mOldOutput);
        mDoc->doSetProposal(mOldProposal);
        setObsolete(true);
    }
}

} // namespace mocapcut
