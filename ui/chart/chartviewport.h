// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace mocapcut {

/**
 * The visible frame range of the signal chart and the zoom/pan arithmetic on
 * it, kept apart from the widget so it can be reasoned about (and tested)
 * without a display. Ranges are in fractional frames; the full range is
 * [0, frameCount - 1].
 */
class ChartViewport {
public:
    /** Fewest frames the chart zooms in to (a few frames per screen is useless). */
    static constexpr double kMinSpan = 12.0;

    void setFrameCount(int frames);
    int frameCount() const { return mFrameCount; }
    double first() const { return mFirst; }
    double last() const { return mLast; }
    double span() const { return mLast - mFirst; }
    bool isFitAll() const;

    void fitAll();
    /** Shows [first, last], clamped to the take and to kMinSpan. */
    void setRange(double first, double last);
    /** Zooms by factor (> 1 zooms in) keeping anchorFrame under the same pixel. */
    void zoom(double factor, double anchorFrame);
    /** Shifts the range by delta frames (clamped at the ends). */
    void pan(double deltaFrames);
    /** Pans the least amount so frame becomes visible with margin (a fraction of the span). */
    void ensureVisible(double frame, double margin = 0.05);

    /** Frame under x pixels inside a plot of the given left/width. */
    double frameAt(double x, double plotLeft, double plotWidth) const
    {
        return plotWidth > 0 ? mFirst + (x - plotLeft) / plotWidth * span() : mFirst;
    }
    /** x pixel of a frame inside a plot of the given left/width. */
    double xOf(double frame, double plotLeft, double plotWidth) const
    {
        return span() > 0 ? plotLeft + (frame - mFirst) / span() * plotWidth : plotLeft;
    }

private:
    double maxLast() const { return mFrameCount > 1 ? mFrameCount - 1 : 1.0; }
    int mFrameCount = 0;
    double mFirst = 0.0;
    double mLast = 1.0;
};

} // namespace mocapcut
