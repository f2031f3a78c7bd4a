// SPDX-License-Identifier: GPL-3.0-or-later
#include "makeloopcontroller.h"

#include "chart/signalchart.h"
#include "cliplistview.h"
#include "document/motiondocument.h"
#include "makeloopdialog.h"
#include "playback/playbackcontroller.h"

#include <QAction>
#include <QMenu>

namespace mocapcut {

MakeLoopController::MakeLoopController(SignalChart *chart, PlaybackController *playback, ClipListView *clips, QWidget *dialogParent)
    : QObject(dialogParent), mChart(chart), mPlayback(playback), mClips(clips), mDialogParent(dialogParent),
      mAction(new QAction(this))
{
    mAction->setObjectName(QStringLiteral("actionMakeLoop"));
    connect(mAction, &QAction::triggered, this, [this] { makeLoop(targetClip()); });
    // The clip list's context menu: the clip under the cursor becomes the current one first.
    mClips->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(mClips, &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        const QModelIndex index = mClips->indexAt(pos);
        if (!index.isValid() || !mDocument)
            return;
        mClips->setCurrentClip(index.row());
        QMenu menu(mClips);
        menu.addAction(mAction);
        menu.exec(mClips->viewport()->mapToGlobal(pos));
    });
    connect(mClips, &ClipListView::clipSelected, this, &MakeLoopController::updateAction);
    retranslate();
    updateAction();
}

void MakeLoopController::setDocument(MotionDocument *document)
{
    if (mDocument)
        disconnect(mDocument, nullptr, this, nullptr);
    mDocument = document;
    if (mDocument)
        connect(mDocument, &MotionDocument::cutsChanged, this, &MakeLoopController::updateAction);
    updateAction();
}

void MakeLoopController::retranslate()
{
    mAction->setText(tr("Make &Loop\u2026"));
    mAction->setToolTip(tr("Trim the clip to the whole cycles whose last frame flows best into the first, for a seamless loop"));
}

int MakeLoopController::targetClip() const
{
    if (!mDocument)
        return -1;
    const int current = mClips->currentClip();
    return current >= 0 ? current : mDocument->clipAt(mPlayback->currentFrame());
}

void MakeLoopController::updateAction()
{
    mAction->setEnabled(mDocument && mDocument->features() && targetClip() >= 0);
}

void MakeLoopController::makeLoop(int clipIndex)
{
    if (!mDocument || clipIndex < 0 || clipIndex >= mDocument->clipCount())
        return;
    const bool wasLooping = mPlayback->isLooping();
    const Clip clip = mDocument->clip(clipIndex);
    MakeLoopDialog dialog(*mDocument, clipIndex, mDialogParent);
    connect(&dialog, &MakeLoopDialog::previewChanged, this, [this](int first, int last) {
        if (first < 0) {
            mChart->clearSelectedRange();
            mPlayback->pause();
            return;
        }
        mChart->setSelectedRange(first, last);
        mPlayback->setLooping(true);
        mPlayback->playRange(first, last);
    });
    const bool accepted = dialog.exec() == QDialog::Accepted;
    // Back to what the window showed before: the clip selected, playback as it was.
    mPlayback->pause();
    mPlayback->setLooping(wasLooping);
    mChart->clearSelectedRange();
    mPlayback->setRange(clip.first, clip.last);
    if (!accepted || !mDocument)
        return;
    const EditResult r = mDocument->setClipLoop(clipIndex, dialog.range());
    emit statusMessage(r.ok() ? tr("Clip %1 now loops over frames %2-%3.").arg(clipIndex + 1).arg(dialog.range().first).arg(dialog.range().last)
                              : r.reason);
}

} // namespace mocapcut
