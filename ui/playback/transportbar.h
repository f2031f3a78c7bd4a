// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QAction;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QToolButton;
QT_END_NAMESPACE

namespace mocapcut {

class PlaybackController;

/**
 * Play/pause, frame stepping, 1 s jumps, speed, loop and the frame/time
 * display. The actions carry the keyboard shortcuts (Space, ←/→,
 * Shift+←/→ and PgUp/PgDn, Home/End, L); the main window adds them to itself
 * so they work wherever the focus is.
 */
class TransportBar : public QWidget {
    Q_OBJECT
public:
    explicit TransportBar(PlaybackController *controller, QWidget *parent = nullptr);

    QList<QAction *> transportActions() const;
    QAction *playAction() const { return mPlay; }
    QAction *loopAction() const { return mLoop; }

    /** With the time and the speed's label, also while they are hidden. */
    QSize sizeHint() const override;
    /** Without the time and the speed's label, which a narrow bar hides (never squeezes). */
    QSize minimumSizeHint() const override;

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    bool event(QEvent *event) override;

private:
    /** Shows the time and the speed's label when the bar has room for them, else hides them. */
    void fitOptionalParts();
    /** What the time and the speed's label take. */
    int optionalWidth() const;
    void retranslateUi();
    void updateFrame(int frame);
    void updatePlaying(bool playing);
    QString formatTime(double seconds) const;
    QString frameTotalText(int frames) const;

    PlaybackController *mController;
    QAction *mPlay = nullptr;
    QAction *mStepBack = nullptr;
    QAction *mStepForward = nullptr;
    QAction *mJumpBack = nullptr;
    QAction *mJumpForward = nullptr;
    QAction *mToStart = nullptr;
    QAction *mToEnd = nullptr;
    QAction *mLoop = nullptr;
    QLabel *mFrameLabel = nullptr;
    QSpinBox *mFrame = nullptr;
    QLabel *mFrameTotal = nullptr;
    QLabel *mTime = nullptr;
    QLabel *mSpeedLabel = nullptr;
    QDoubleSpinBox *mSpeed = nullptr;
};

} // namespace mocapcut
