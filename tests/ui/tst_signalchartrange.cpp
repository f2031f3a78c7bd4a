// SPDX-License-Identifier: GPL-3.0-or-later
// SignalChart: Shift+drag range selection (the query of "find similar motions"),
// its interplay with clip selection, cut drags and Escape, and the strip
// repainting of a drag (partial repaints add up to what a full repaint shows,
// and the cached curves are not re-rendered).
#include "signalcharttestutil.h"

#include <QMenu>
#include <QPaintEvent>
#include <QScreen>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {
/** Records the bounding rects of a widget's paint events. */
struct PaintRecorder : QObject {
    QList<QRect> rects;
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::Paint)
            rects << static_cast<QPaintEvent *>(event)->region().boundingRect();
        return false;
    }
};
} // namespace

class TestSignalChartRange : public QObject, SignalChartFixture {
    Q_OBJECT
private:
    /** Index of the longest clip (its middle is far from any cut line). */
    int longestClip() const
    {
        int best = 0;
        for (int i = 1; i < mDoc->clipCount(); ++i)
            if (mDoc->clip(i).frameCount() > mDoc->clip(best).frameCount())
                best = i;
        return best;
    }
    int middleOf(int clip) const { return (mDoc->clip(clip).first + mDoc->clip(clip).last) / 2; }
    void shiftDrag(int from, int to, bool release = true) { drag(from, to, Qt::ShiftModifier, release, 6); }
    /** Frames one pixel spans, the precision of a mouse gesture. */
    double frameTolerance() const { return 1.0 + mChart->visibleRange().span() / mChart->plotRect().width(); }
    /** Runs the context menu at a position and triggers the action whose text starts with prefix. */
    QString triggerContextAction(QPointF pos, const QString &prefix)
    {
        QString found;
        QTimer::singleShot(50, this, [&] {
            auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
            if (!menu)
                return;
            for (QAction *a : menu->actions())
                if (a->text().startsWith(prefix)) {
                    found = a->text();
                    a->trigger();
                }
            menu->close();
        });
        QContextMenuEvent event(QContextMenuEvent::Mouse, pos.toPoint(), vp()->mapToGlobal(pos.toPoint()));
        QApplication::sendEvent(vp(), &event);
        return found;
    }

private slots:
    void init() { QVERIFY(setUp()); }
    void cleanup() { tearDown(); }

    void shiftDragSelectsFrames_data()
    {
        QTest::addColumn<double>("fromFraction");
        QTest::addColumn<double>("toFraction");
        QTest::newRow("left to right") << 0.2 << 0.45;
        QTest::newRow("right to left") << 0.7 << 0.55;
    }
    void shiftDragSelectsFrames()
    {
        QFETCH(double, fromFraction);
        QFETCH(double, toFraction);
        QSignalSpy ranges(mChart.get(), &SignalChart::rangeSelected);
        QSignalSpy clips(mChart.get(), &SignalChart::clipSelected);
        const std::vector<int> cutsBefore = mDoc->cutList().cutFrames();
        const int undoBefore = mDoc->undoStack()->count();
        const ChartViewport viewBefore = mChart->visibleRange();
        // Start in the middle of a clip so the press is not on a cut line.
        int from = int(mDoc->frameCount() * fromFraction);
        from = middleOf(mDoc->clipAt(from));
        const int to = int(mDoc->frameCount() * toFraction);
        QVERIFY(!mChart->hasSelectedRange());
        shiftDrag(from, to);

        QVERIFY(mChart->hasSelectedRange());
        const auto [first, last] = mChart->selectedRange();
        QVERIFY2(std::abs(first - std::min(from, to)) <= frameTolerance(), qPrintable(QString::number(first)));
        QVERIFY2(std::abs(last - std::max(from, to)) <= frameTolerance(), qPrintable(QString::number(last)));
        QCOMPARE(ranges.count(), 1);
        QCOMPARE(ranges.first().at(0).toInt(), first);
        QCOMPARE(ranges.first().at(1).toInt(), last);
        // Not a pan, not an edit, not a clip selection.
        QCOMPARE(mChart->visibleRange().first(), viewBefore.first());
        QCOMPARE(mChart->visibleRange().last(), viewBefore.last());
        QCOMPARE(mDoc->cutList().cutFrames(), cutsBefore);
        QCOMPARE(mDoc->undoStack()->count(), undoBefore);
        QCOMPARE(clips.count(), 0);
    }

    void escapeAndClickClearTheRange()
    {
        const int a = middleOf(longestClip());
        shiftDrag(a, a + 300);
        QVERIFY(mChart->hasSelectedRange());
        QTest::keyClick(mChart.get(), Qt::Key_Escape);
        QVERIFY(!mChart->hasSelectedRange());
        QCOMPARE(mChart->selectedRange(), std::make_pair(-1, -1));

        shiftDrag(a, a + 300);
        QVERIFY(mChart->hasSelectedRange());
        QSignalSpy clips(mChart.get(), &SignalChart::clipSelected);
        QTest::mouseClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(a).toPoint());
        QVERIFY(!mChart->hasSelectedRange());
        QCOMPARE(clips.count(), 1);
        QCOMPARE(mChart->selectedClip(), mDoc->clipAt(a));

        // Escape in the middle of the gesture cancels it: no range, no signal. (The click put
        // the playhead at a, and a press on the playhead scrubs: start elsewhere.)
        QSignalSpy ranges(mChart.get(), &SignalChart::rangeSelected);
        shiftDrag(a + 60, a + 300, false);
        QVERIFY(mChart->hasSelectedRange());
        QTest::keyClick(mChart.get(), Qt::Key_Escape);
        QVERIFY(!mChart->hasSelectedRange());
        sendMouse(vp(), QEvent::MouseButtonRelease, posOf(a + 300), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
        QVERIFY(!mChart->hasSelectedRange());
        QCOMPARE(ranges.count(), 0);
    }

    void rangeAndClipSelectionReplaceEachOther()
    {
        const int clip = longestClip();
        QTest::mouseClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(middleOf(clip)).toPoint());
        QCOMPARE(mChart->selectedClip(), clip);
        QSignalSpy clips(mChart.get(), &SignalChart::clipSelected);
        shiftDrag(middleOf(clip) + 60, middleOf(clip) + 200); // not on the playhead the click left there
        QCOMPARE(mChart->selectedClip(), -1);
        QCOMPARE(clips.count(), 1);
        QCOMPARE(clips.first().at(0).toInt(), -1);
        // Selecting a clip from outside (the clip list) drops the range.
        mChart->setSelectedClip(clip);
        QVERIFY(!mChart->hasSelectedRange());
        // So does another take.
        mChart->setSelectedRange(10, 500);
        QCOMPARE(mChart->selectedRange(), std::make_pair(10, 500));
        mChart->setDocument(nullptr);
        QVERIFY(!mChart->hasSelectedRange());
    }

    void contextMenuFindsSimilarForRangeOrClip()
    {
        QSignalSpy requests(mChart.get(), &SignalChart::findSimilarRequested);
        const int clip = longestClip();
        const int a = middleOf(clip);
        shiftDrag(a - 100, a + 100);
        const auto [first, last] = mChart->selectedRange();
        QString text = triggerContextAction(posOf(a), QStringLiteral("Find &Similar Motions"));
        QVERIFY2(!text.isEmpty(), "no \"Find Similar Motions\" entry in the context menu");
        QCOMPARE(requests.count(), 1);
        QCOMPARE(requests.last().at(0).toInt(), first);
        QCOMPARE(requests.last().at(1).toInt(), last);

        // Outside the range: the clip under the cursor.
        const int other = clip > 0 ? clip - 1 : clip + 1;
        text = triggerContextAction(posOf(middleOf(other)), QStringLiteral("Find &Similar Motions"));
        QVERIFY(!text.isEmpty());
        QCOMPARE(requests.count(), 2);
        QCOMPARE(requests.last().at(0).toInt(), mDoc->clip(other).first);
        QCOMPARE(requests.last().at(1).toInt(), mDoc->clip(other).last);
    }

    void cutDragWithARangeIsOneUndoEntry()
    {
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        mChart->setSelectedRange(from - 50, from + 50);
        const int to = from + (mDoc->cut(i + 1).frame - from) / 2;
        const int before = mDoc->undoStack()->count();
        // A Shift-drag that starts on a cut moves the cut (without snapping), it selects no range.
        QSignalSpy ranges(mChart.get(), &SignalChart::rangeSelected);
        drag(from, to, Qt::ShiftModifier);
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        QVERIFY(std::abs(mDoc->cut(i).frame - to) <= 2);
        QCOMPARE(ranges.count(), 0);
        QCOMPARE(mChart->selectedRange(), std::make_pair(from - 50, from + 50));
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->cut(i).frame, from);
    }

    void dragRepaintsStripsFromTheCachedCurves()
    {
        mChart->setShowBoneAngles(true);
        QCoreApplication::processEvents();
        vp()->repaint();
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const int to = from + (mDoc->cut(i + 1).frame - from) / 2;
        PaintRecorder recorder;
        vp()->installEventFilter(&recorder);
        sendMouse(vp(), QEvent::MouseButtonPress, posOf(from), Qt::LeftButton, Qt::LeftButton);
        QTest::qWait(20); // the legend grew with the bone curves: let the chart's layout settle
        recorder.rects.clear();
        const int renders = mChart->curveRenderCount();
        for (int s = 1; s <= 8; ++s) {
            sendMouse(vp(), QEvent::MouseMove, posOf(from + (to - from) * s / 8.0), Qt::NoButton, Qt::LeftButton);
            QCoreApplication::processEvents();
        }
        QVERIFY(mDoc->cut(i).frame != from);
        QVERIFY(!recorder.rects.isEmpty());
        // Strips: each repaint is narrow next to the plot (the curves are 1,300+ px wide).
        const int width = int(mChart->plotRect().width());
        for (const QRect &r : std::as_const(recorder.rects))
            QVERIFY2(r.width() < width / 3, qPrintable(QStringLiteral("%1 px of %2").arg(r.width()).arg(width)));
        QCOMPARE(mChart->curveRenderCount(), renders);

        // What the strips left on screen is what a full repaint draws.
        const QImage onScreen = mChart->screen()->grabWindow(mChart->winId()).toImage();
        if (onScreen.isNull() || onScreen.size() != mChart->size() * mChart->devicePixelRatioF())
            QSKIP("the platform cannot grab the window");
        const QImage full = mChart->grab().toImage();
        QCOMPARE(onScreen.convertToFormat(QImage::Format_RGB32), full.convertToFormat(QImage::Format_RGB32));
        sendMouse(vp(), QEvent::MouseButtonRelease, posOf(to), Qt::LeftButton, Qt::NoButton);

        // Zooming changes the curves: they are rendered again.
        QTest::keyClick(mChart.get(), Qt::Key_Plus);
        QCoreApplication::processEvents();
        vp()->repaint();
        QVERIFY(mChart->curveRenderCount() > renders);
    }
};

QTEST_MAIN(TestSignalChartRange)
#include "tst_signalchartrange.moc"
