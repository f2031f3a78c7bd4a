// SPDX-License-Identifier: GPL-3.0-or-later
#include "chartviewport.h"

#include <algorithm>

namespace mocapcut {

void ChartViewport::setFrameCount(int frames)
{
    mFrameCount = std::max(0, frames);
    fitAll();
}

bool ChartViewport::isFitAll() const
{
    return mFirst <= 0.0 && mLast >= maxLast();
}

void ChartViewport::fitAll()
{
    mFirst = 0.0;
    mLast = maxLast();
}

void ChartViewport::setRange(double first, double last)
{
    const double full = maxLast();
    double span = std::clamp(last - first, std::min(kMinSpan, full), full);
    first = std::clamp(first, 0.0, full - span);
    mFirst = first;
    mLast = first + span;
}

void ChartViewport::zoom(double factor, double anchorFrame)
{
    if (factor <= 0.0)
        return;
    const double newSpan = span() / factor;
    const double t = span() > 0 ? (anchorFrame - mFirst) / span() : 0.5;
    const double first = anchorFrame - t * newSpan;
    setRange(first, first + newSpan);
}

void ChartViewport::pan(double deltaFrames)
{
    setRange(mFirst + deltaFrames, mLast + deltaFrames);
}

void ChartViewport::ensureVisible(double frame, double margin)
{
    const double m = span() * margin;
    if (frame < mFirst + m)
        pan(frame - m - mFirst);
    else if (frame > mLast - m)
        pan(frame + m - mLast);
}

} // namespace mocapcut
