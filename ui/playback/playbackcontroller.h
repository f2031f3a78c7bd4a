// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace mocapcut {

/**
 * The editor's clock: current frame, play/pause, speed and looping. The 3D
 * view, the chart's playhead, the transport bar and the status bar all follow
 * frameChanged(), so they stay in sync.
 *
 * Playback is driven by wall time (QElapsedTimer), not by counting timer
 * ticks: the frame shown is start + elapsed · speed / frameTime, so a slow
 * repaint drops frames instead of slowing the motion down.
 */
class PlaybackController : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 4.0;

    explicit PlaybackController(QObject *parent = nullptr);

    /** Sets the take's length and frame time; stops and goes to frame 0. */
    void setTake(int frameCount, double frameTime);
    int frameCount() const { return mFrameCount; }
    double frameTime() const { return mFrameTime; }

    int currentFrame() const { return mFrame; }
    bool isPlaying() const { return mPlaying; }
    double speed() const { return mSpeed; }
    bool isLooping() const { return mLoop; }
    /** Inclusive frame range playback stays in when looping (the selected clip); -1 = whole take. */
    int rangeFirst() const { return mRangeFirst; }
    int rangeLast() const { return mRangeLast; }
    /** Current frame in seconds. */
    double currentTime() const { return mFrame * mFrameTime; }

public slots:
    void setFrame(int frame);
    void play();
    void pause();
    void togglePlay();
    void setSpeed(double speed);
    void setLooping(bool loop);
    /** The range looping keeps to (normally the selected clip); first < 0 clears it. */
    void setRange(int first, int last);
    /** Plays [first, last] from its start (double click on a clip). */
    void playRange(int first, int last);
    void stepFrames(int delta);
    void stepSeconds(double seconds);
    void goToStart();
    void goToEnd();

signals:
    void frameChanged(int frame);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void loopingChanged(bool loop);

private:
    void tick();
    void restartClock();
    int playFirst() const;
    int playLast() const;

    QTimer mTimer;
    QElapsedTimer mClock;
    int mFrameCount = 0;
    double mFrameTime = 1.0 / 120.0;
    int mFrame = 0;
    int mClockStartFrame = 0;
    bool mPlaying = false;
    double mSpeed = 1.0;
    bool mLoop = false;
    int mRangeFirst = -1;
    int mRangeLast = -1;
    bool mStopAtRangeEnd = false;
};

} // namespace mocapcut
