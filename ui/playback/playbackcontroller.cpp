// SPDX-License-Identifier: GPL-3.0-or-later
#include "playbackcontroller.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

PlaybackController::PlaybackController(QObject *parent)
    : QObject(parent)
{
    mTimer.setTimerType(Qt::PreciseTimer);
    mTimer.setInterval(4); // polls faster than any frame time; the frame comes from the clock
    connect(&mTimer, &QTimer::timeout, this, &PlaybackController::tick);
}

void PlaybackController::setTake(int frameCount, double frameTime)
{
    pause();
    mFrameCount = std::max(0, frameCount);
    mFrameTime = frameTime > 0 ? frameTime : 1.0 / 120.0;
    mRangeFirst = mRangeLast = -1;
    mFrame = -1;
    setFrame(0);
}

void PlaybackController::setFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, mFrameCount - 1));
    if (frame == mFrame)
        return;
    mFrame = frame;
    if (mPlaying)
        restartClock();
    emit frameChanged(frame);
}

int PlaybackController::playFirst() const
{
    return (mLoop || mStopAtRangeEnd) && mRangeFirst >= 0 ? mRangeFirst : 0;
}

int PlaybackController::playLast() const
{
    return (mLoop || mStopAtRangeEnd) && mRangeFirst >= 0 ? std::min(mRangeLast, mFrameCount - 1)
                                                           : mFrameCount - 1;
}

void PlaybackController::play()
{
    if (mPlaying || mFrameCount < 2)
        return;
    // Starting at the end (or outside the loop) starts over.
    if (mFrame >= playLast() || mFrame < playFirst())
        setFrame(playFirst());
    mPlaying = true;
    restartClock();
    mTimer.start();
    emit playingChanged(true);
}

void PlaybackController::pause()
{
    mStopAtRangeEnd = false;
    if (!mPlaying)
        return;
    mPlaying = false;
    mTimer.stop();
    emit playingChanged(false);
}

void PlaybackController::togglePlay()
{
    if (mPlaying)
        pause();
    else
        play();
}

void PlaybackController::restartClock()
{
    mClockStartFrame = mFrame;
    mClock.start();
}

void PlaybackController::tick()
{
    const double elapsed = mClock.nsecsElapsed() * 1e-9 * mSpeed;
    int frame = mClockStartFrame + int(std::floor(elapsed / mFrameTime));
    const int first = playFirst();
    const int last = playLast();
    if (frame > last) {
        if (mLoop && last > first) {
            frame = first + (frame - first) % (last - first + 1);
            mFrame = frame;
            restartClock();
            emit frameChanged(frame);
            return;
        }
        mFrame = last;
        emit frameChanged(last);
        pause();
        return;
    }
    if (frame != mFrame) {
        mFrame = frame;
        emit frameChanged(frame);
    }
}

void PlaybackController::setSpeed(double speed)
{
    speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
    if (speed == mSpeed)
        return;
    mSpeed = speed;
    if (mPlaying)
        restartClock();
    emit speedChanged(speed);
}

void PlaybackController::setLooping(bool loop)
{
    if (loop == mLoop)
        return;
    mLoop = loop;
    emit loopingChanged(loop);
}

void PlaybackController::setRange(int first, int last)
{
    if (first < 0 || last < first) {
        mRangeFirst = mRangeLast = -1;
        return;
    }
    mRangeFirst = first;
    mRangeLast = last;
}

void PlaybackController::playRange(int first, int last)
{
    pause();
    setRange(first, last);
    mStopAtRangeEnd = true;
    setFrame(first);
    play();
    mStopAtRangeEnd = true;
}

void PlaybackController::stepFrames(int delta)
{
    pause();
    setFrame(mFrame + delta);
}

void PlaybackController::stepSeconds(double seconds)
{
    setFrame(mFrame + int(std::lround(seconds / mFrameTime)));
}

void PlaybackController::goToStart() { setFrame(0); }
void PlaybackController::goToEnd() { setFrame(mFrameCount - 1); }

} // namespace mocapcut
