// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The signal-chart widget tests' fixture (header-only): the sample take in a
// shown 1400x320 chart, and mouse helpers in frame coordinates.

#include "chart/signalchart.h"
#include "uitestutil.h"

#include <QTest>
#include <algorithm>
#include <memory>

namespace mocapcut::uitest {

/** Mixed into a test class next to QObject; call setUp() from init() and tearDown() from cleanup(). */
class SignalChartFixture {
protected:
    std::unique_ptr<MotionDocument> mDoc;
    std::unique_ptr<SignalChart> mChart;

    /** Loads the sample take into a shown chart with snapping off; false if something is off. */
    bool setUp()
    {
        mDoc = loadDocument();
        mChart = std::make_unique<SignalChart>();
        mChart->resize(1400, 320);
        mChart->setDocument(mDoc.get());
        mChart->setSnapping(false);
        mChart->show();
        if (!QTest::qWaitForWindowExposed(mChart.get()))
            return false;
        QCoreApplication::processEvents();
        return mDoc->cutCount() > 5 && mChart->plotRect().width() > 1000;
    }
    void tearDown()
    {
        mChart.reset();
        mDoc.reset();
    }

    QWidget *vp() const { return mChart->viewport(); }
    /** Viewport position of a frame, at a fraction of the plot's height. */
    QPointF posOf(double frame, double yFraction = 0.6) const
    {
        const QRectF plot = mChart->plotRect();
        const QPointF scene(mChart->xOfFrame(frame), plot.top() + plot.height() * yFraction);
        return QPointF(mChart->mapFromScene(scene));
    }
    /** A cut far from its neighbours, so drags have room. */
    int roomyCut() const
    {
        int best = -1, bestGap = 0;
        for (int i = 1; i + 1 < mDoc->cutCount(); ++i) {
            const int gap = std::min(mDoc->cut(i).frame - mDoc->cut(i - 1).frame,
                                     mDoc->cut(i + 1).frame - mDoc->cut(i).frame);
            if (gap > bestGap) {
                bestGap = gap;
                best = i;
            }
        }
        return best;
    }
    /** Drags from frame to target in a few steps (a cut, a range with Shift, ...). */
    void drag(int frame, int target, Qt::KeyboardModifiers mods = Qt::NoModifier, bool release = true,
              int steps = 5)
    {
        sendMouse(vp(), QEvent::MouseButtonPress, posOf(frame), Qt::LeftButton, Qt::LeftButton, mods);
        for (int s = 1; s <= steps; ++s)
            sendMouse(vp(), QEvent::MouseMove, posOf(frame + (target - frame) * double(s) / steps), Qt::NoButton,
                      Qt::LeftButton, mods);
        if (release)
            sendMouse(vp(), QEvent::MouseButtonRelease, posOf(target), Qt::LeftButton, Qt::NoButton, mods);
    }
};

} // namespace mocapcut::uitest
