// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/detector.h"
#include "chart/loopbrackets.h"
#include "signalcharttestutil.h"

#include <QLegend>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

#include <cmath>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestSignalChart : public QObject, SignalChartFixture {
    Q_OBJECT
private slots:
    void init() { QVERIFY(setUp()); }
    void cleanup() { tearDown(); }

    /** A clip's loop range is a bracket (and a tint) inside the clip, with a tooltip; a drag into it says it cleared it. */
    void loopRangeIsShownAndCutEditsReportClearingIt()
    {
        const int i = roomyCut();
        const int first = mDoc->cut(i).frame, last = mDoc->cut(i + 1).frame - 1;
        const LoopRange loop{first + (last - first) / 4, first + (last - first) * 3 / 4, 1};
        QVERIFY(mDoc->setClipLoop(i + 1, loop).ok());
        QCoreApplication::processEvents();
        CutColumns::Mapping map;
        map.first = 0;
        map.left = mChart->xOfFrame(0);
        map.pixelsPerFrame = mChart->xOfFrame(1) - mChart->xOfFrame(0);
        const double mid = mChart->xOfFrame((loop.first + loop.last) / 2.0);
        QCOMPARE(LoopBrackets::clipAt(mDoc->cutList(), map, mid), i + 1);
        QCOMPARE(LoopBrackets::clipAt(mDoc->cutList(), map, mChart->xOfFrame(first + 2)), -1);  // the clip, not its loop
        QVERIFY(LoopBrackets::toolTip(mDoc->cutList(), i + 1, mDoc->frameTime())
                    .contains(QStringLiteral("Loop range of clip %1: frames %2\u2013%3").arg(i + 2).arg(loop.first).arg(loop.last)));
        // The bracket's bar is drawn in the loop colour inside the loop and nowhere else in its strip.
        const QRectF strip = LoopBrackets::strip(mChart->plotRect(), SignalChart::kLabelStripHeight);
        const QImage shot = vp()->grab().toImage();
        const auto colourAt = [&](double frame) {
            const QPoint p = mChart->mapFromScene(QPointF(mChart->xOfFrame(frame), strip.top() + 1));
            return shot.pixelColor(p);
        };
        QCOMPARE(colourAt((loop.first + loop.last) / 2.0).rgb(), LoopBrackets::color().rgb());
        QVERIFY(colourAt(first + 2).rgb() != LoopBrackets::color().rgb());
        QVERIFY(colourAt(loop.last + 5).rgb() != LoopBrackets::color().rgb());
        // Dragging the clip's end into the loop: the loop goes in the drag's one entry, the status bar names the clip.
        QSignalSpy status(mChart.get(), &SignalChart::statusMessage);
        const int before = mDoc->undoStack()->count();
        drag(last + 1, (loop.first + loop.last) / 2);
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        QVERIFY(!mDoc->clip(i + 1).loop.isSet());
        bool named = false;
        for (const QList<QVariant> &args : std::as_const(status))
            named = named || args.at(0).toString().contains(QStringLiteral("The loop of clip %1").arg(i + 2));
        QVERIFY(named);
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->clip(i + 1).loop, loop);
    }

    /** A short chart (a 720-pixel screen while reviewing) hides the series legend: its row goes to the plot. */
    void shortChartGivesTheLegendRowToThePlot()
    {
        const auto plotHeightAt = [this](int height) {
            mChart->resize(mChart->width(), height);
            QCoreApplication::processEvents();
            return mChart->plotRect().height();
        };
        const double tall = plotHeightAt(SignalChart::kMinHeightForLegend + 10);
        QVERIFY(mChart->chart()->legend()->isVisible());
        const double shortPlot = plotHeightAt(SignalChart::kMinHeightForLegend - 10);
        QVERIFY(!mChart->chart()->legend()->isVisible());
        // 20 pixels less chart, yet a taller plot: the legend's row was more than that.
        QVERIFY2(shortPlot > tall, qPrintable(QStringLiteral("%1 vs %2").arg(shortPlot).arg(tall)));
        plotHeightAt(400);
        QVERIFY(mChart->chart()->legend()->isVisible());
    }

    void seriesAreReduced()
    {
        const int width = int(mChart->plotRect().width());
        QVERIFY(mChart->filteredPointCount() > 100);
        QVERIFY2(mChart->filteredPointCount() <= 2 * width * mChart->devicePixelRatioF() + 2,
                 qPrintable(QString::number(mChart->filteredPointCount())));
        // The x mapping round-trips.
        QCOMPARE(qRound(mChart->frameAtX(mChart->xOfFrame(1234))), 1234);
    }

    void dragIsOneUndoEntry()
    {
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const int to = from + (mDoc->cut(i + 1).frame - from) / 2;
        const int before = mDoc->undoStack()->count();
        drag(from, to);
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        QVERIFY(mDoc->indexOfCut(from) < 0);
        const int landed = mDoc->cut(i).frame;
        QVERIFY2(std::abs(landed - to) <= 2, qPrintable(QStringLiteral("%1 vs %2").arg(landed).arg(to)));
        QVERIFY(mDoc->cut(i).isConfirmed());
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->cut(i).frame, from);
        QCOMPARE(mDoc->undoStack()->index(), before);
    }

    /**
     * Dragging a cut past its neighbour stops the editing rules' minimum clip short of it (not one
     * frame short), on either side: no clip of a frame or two is left behind.
     */
    void dragStopsAMinimumClipBeforeTheNeighbour()
    {
        const int minClip = mDoc->minClipFrames();
        QVERIFY2(minClip > 2, qPrintable(QString::number(minClip)));
        QCOMPARE(minClip, int(std::lround(minClipSeconds(mDoc->detectionParams()) / mDoc->frameTime())));
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const int next = mDoc->cut(i + 1).frame, previous = mDoc->cut(i - 1).frame;
        const int cuts = mDoc->cutCount();
        drag(from, next + 40);
        QCOMPARE(mDoc->cutCount(), cuts);
        QCOMPARE(mDoc->cut(i).frame, next - minClip);
        QCOMPARE(mDoc->clip(i + 1).frameCount(), minClip);
        QCOMPARE(mDoc->cut(i + 1).frame, next);
        drag(next - minClip, previous - 40);
        QCOMPARE(mDoc->cut(i).frame, previous + minClip);
        QCOMPARE(mDoc->clip(i).frameCount(), minClip);
        QCOMPARE(mDoc->cut(i - 1).frame, previous);
    }

    void dragBackToStartLeavesNoEntry()
    {
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const int before = mDoc->undoStack()->count();
        sendMouse(vp(), QEvent::MouseButtonPress, posOf(from), Qt::LeftButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseMove, posOf(from + 20), Qt::NoButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseMove, posOf(from + 40), Qt::NoButton, Qt::LeftButton);
        QCOMPARE(mDoc->cut(i).frame == from, false);
        sendMouse(vp(), QEvent::MouseMove, posOf(from), Qt::NoButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseButtonRelease, posOf(from), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(mDoc->cut(i).frame, from);
        QCOMPARE(mDoc->undoStack()->count(), before);
    }

    void escapeRestores()
    {
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const CutState state = mDoc->cut(i).state;
        const int before = mDoc->undoStack()->count();
        drag(from, from + 40, Qt::NoModifier, false);
        QVERIFY(mDoc->cut(i).frame != from);
        QTest::keyClick(mChart.get(), Qt::Key_Escape);
        QCOMPARE(mDoc->cut(i).frame, from);
        QCOMPARE(mDoc->cut(i).state, state);
        sendMouse(vp(), QEvent::MouseButtonRelease, posOf(from + 40), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(mDoc->cut(i).frame, from);
        QCOMPARE(mDoc->undoStack()->count(), before);
    }

    void dragSnapsToExtremaUnlessShift()
    {
        mChart->setSnapping(true);
        const int i = roomyCut();
        const int from = mDoc->cut(i).frame;
        const int to = from + (mDoc->cut(i + 1).frame - from) / 2;
        const std::vector<float> &f = mDoc->detection()->filtered;
        auto isExtremum = [&](int x) {
            // Local extremum of the filtered signal (plateaus count at their middle, so allow a few frames).
            for (int d = 0; d <= 3; ++d)
                for (int s : {x - d, x + d})
                    if (s > 0 && s + 1 < int(f.size())
                        && ((f[size_t(s)] >= f[size_t(s - 1)] && f[size_t(s)] >= f[size_t(s + 1)])
                            || (f[size_t(s)] <= f[size_t(s - 1)] && f[size_t(s)] <= f[size_t(s + 1)])))
                        return true;
            return false;
        };
        drag(from, to, Qt::ShiftModifier);
        const int free = mDoc->cut(i).frame;
        QVERIFY(std::abs(free - to) <= 2);
        mDoc->undoStack()->undo();
        drag(from, to);
        const int snapped = mDoc->cut(i).frame;
        const double tolFrames = 10.0 * mChart->visibleRange().span() / mChart->plotRect().width();
        if (std::abs(snapped - to) > 2) // moved away from the cursor: must be onto an extremum
            QVERIFY(isExtremum(snapped));
        QVERIFY(std::abs(snapped - to) <= tolFrames + 2);
    }

    void doubleClickInserts()
    {
        const int i = roomyCut();
        const int frame = mDoc->cut(i).frame + (mDoc->cut(i + 1).frame - mDoc->cut(i).frame) / 3;
        const int cuts = mDoc->cutCount();
        const int before = mDoc->undoStack()->count();
        QTest::mouseDClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(frame).toPoint());
        QCOMPARE(mDoc->cutCount(), cuts + 1);
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        const int inserted = mDoc->cut(i + 1).frame;
        QVERIFY(std::abs(inserted - frame) <= 2);
        QVERIFY(mDoc->cut(i + 1).isConfirmed());
        QCOMPARE(mChart->selectedCutFrame(), inserted);
    }

    void deleteKeyRemovesSelectedCut()
    {
        const int i = roomyCut();
        const int frame = mDoc->cut(i).frame;
        const int cuts = mDoc->cutCount();
        const int before = mDoc->undoStack()->count();
        QTest::mouseClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(frame).toPoint());
        QCOMPARE(mChart->selectedCutFrame(), frame);
        QCOMPARE(mDoc->undoStack()->count(), before); // a click is not an edit
        QTest::keyClick(mChart.get(), Qt::Key_Delete);
        QCOMPARE(mDoc->cutCount(), cuts - 1);
        QCOMPARE(mDoc->indexOfCut(frame), -1);
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        mDoc->undoStack()->undo();
        QVERIFY(mDoc->indexOfCut(frame) >= 0);
    }

    void enterConfirmsAndInsertKeyInserts()
    {
        const int i = roomyCut();
        const int frame = mDoc->cut(i).frame;
        QVERIFY(!mDoc->cut(i).isConfirmed());
        QTest::mouseClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(frame).toPoint());
        QTest::keyClick(mChart.get(), Qt::Key_Return);
        QVERIFY(mDoc->cut(i).isConfirmed());

        const int at = frame + (mDoc->cut(i + 1).frame - frame) / 2;
        mChart->setPlayheadFrame(at);
        const int cuts = mDoc->cutCount();
        QTest::keyClick(mChart.get(), Qt::Key_I);
        QCOMPARE(mDoc->cutCount(), cuts + 1);
        QVERIFY(mDoc->indexOfCut(at) >= 0);
        QTest::keyClick(mChart.get(), Qt::Key_Insert); // same frame again: refused, nothing pushed
        QCOMPARE(mDoc->cutCount(), cuts + 1);
    }

    void ctrlArrowsJumpBetweenCuts()
    {
        QSignalSpy spy(mChart.get(), &SignalChart::playheadScrubbed);
        mChart->setPlayheadFrame(0);
        QTest::keyClick(mChart.get(), Qt::Key_Right, Qt::ControlModifier);
        QCOMPARE(mChart->playheadFrame(), mDoc->cut(0).frame);
        QTest::keyClick(mChart.get(), Qt::Key_Right, Qt::ControlModifier);
        QCOMPARE(mChart->playheadFrame(), mDoc->cut(1).frame);
        QTest::keyClick(mChart.get(), Qt::Key_Left, Qt::ControlModifier);
        QCOMPARE(mChart->playheadFrame(), mDoc->cut(0).frame);
        QCOMPARE(spy.count(), 3);
        QCOMPARE(spy.last().at(0).toInt(), mDoc->cut(0).frame);
    }

    void clickSelectsClipAndScrubs()
    {
        QSignalSpy clips(mChart.get(), &SignalChart::clipSelected);
        QSignalSpy scrub(mChart.get(), &SignalChart::playheadScrubbed);
        const int i = roomyCut();
        const int frame = (mDoc->cut(i).frame + mDoc->cut(i + 1).frame) / 2;
        QTest::mouseClick(vp(), Qt::LeftButton, Qt::NoModifier, posOf(frame).toPoint());
        QCOMPARE(clips.count(), 1);
        QCOMPARE(clips.first().at(0).toInt(), i + 1);
        QCOMPARE(mChart->selectedClip(), i + 1);
        QVERIFY(std::abs(mChart->playheadFrame() - frame) <= 2);
        QVERIFY(scrub.count() >= 1);
        // Dragging in the label strip scrubs.
        const QRectF plot = mChart->plotRect();
        const QPointF strip = mChart->mapFromScene(QPointF(mChart->xOfFrame(500), plot.top() + 8));
        QTest::mousePress(vp(), Qt::LeftButton, Qt::NoModifier, strip.toPoint());
        QVERIFY(std::abs(mChart->playheadFrame() - 500) <= 3);
        QTest::mouseRelease(vp(), Qt::LeftButton, Qt::NoModifier, strip.toPoint());
    }

    void wheelZoomsAroundCursorAndPanDrags()
    {
        QVERIFY(mChart->visibleRange().isFitAll());
        const QPointF at = posOf(2000);
        QWheelEvent wheel(at, mChart->mapToGlobal(at), QPoint(), QPoint(0, 480), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(vp(), &wheel);
        const ChartViewport r = mChart->visibleRange();
        QVERIFY(r.span() < mDoc->frameCount() / 1.5);
        QVERIFY(std::abs(mChart->frameAtX(mChart->mapToScene(at.toPoint()).x()) - 2000) < r.span() * 0.01 + 1);
        const double first = r.first();
        // Pan: drag the background to the left shows later frames.
        const QPointF a = posOf(r.first() + r.span() * 0.7, 0.9);
        const QPointF b = a - QPointF(200, 0);
        sendMouse(vp(), QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseMove, (a + b) / 2, Qt::NoButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton);
        sendMouse(vp(), QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
        QVERIFY(mChart->visibleRange().first() > first);
        QTest::keyClick(mChart.get(), Qt::Key_F);
        QVERIFY(mChart->visibleRange().isFitAll());
    }

    void undoRedoRepaintsFromDocument()
    {
        // The chart follows document changes it did not make.
        const int cuts = mDoc->cutCount();
        QVERIFY(mDoc->insertCut(10).ok());
        QCOMPARE(mDoc->cutCount(), cuts + 1);
        QTest::qWait(10);
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->cutCount(), cuts);
        const QImage img = mChart->grab().toImage();
        QVERIFY(!img.isNull());
    }
};

QTEST_MAIN(TestSignalChart)
#include "tst_signalchart.moc"
