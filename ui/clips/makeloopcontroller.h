// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QPointer>

class QAction;
class QWidget;

namespace mocapcut {

class ClipListView;
class MotionDocument;
class PlaybackController;
class SignalChart;

/**
 * Owns "Make Loop…" (the Clip menu and the clip list's context menu): for the selected clip
 * (or the one under the playhead) it opens MakeLoopDialog, previews each proposal on the
 * chart (as the selected range) and as a loop in the player, restores both when the dialog
 * closes, and on accept makes the proposal the clip's loop range (one undo entry).
 */
class MakeLoopController : public QObject {
    Q_OBJECT
public:
    MakeLoopController(SignalChart *chart, PlaybackController *playback, ClipListView *clips, QWidget *dialogParent);

    QAction *action() const { return mAction; }
    void setDocument(MotionDocument *document);
    void retranslate();
    /** Opens the dialog for clip index (does nothing without a document or clip). */
    void makeLoop(int clipIndex);

signals:
    void statusMessage(const QString &text);

private:
    void updateAction();
    int targetClip() const;

    SignalChart *mChart;
    PlaybackController *mPlayback;
    ClipListView *mClips;
    QWidget *mDialogParent;
    QAction *mAction;
    QPointer<MotionDocument> mDocument;
};

} // namespace mocapcut
