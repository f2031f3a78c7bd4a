// SPDX-License-Identifier: GPL-3.0-or-later
// Signal chart redraw cost for takes of 10k, 100k and 432k frames (one hour at
// 120 fps), fit-all, 1600x320, bone angles shown, a cut every ~2.4 s:
// - BM_ChartZoomRedraw: a full redraw after zoom/pan (reduce + replace + paint);
// - BM_ChartDragStep: one step of a cut drag as the editor runs it (document move,
//   then the event loop paints what the chart marked dirty);
// - BM_ChartDragStepFullRepaint: the same step with a forced full repaint (the
//   cost of a step when the whole viewport is dirty, curves from the cache);
// - BM_ChartPlayheadStep: playback moving the playhead a frame.
// Counters: paints (viewport paint events per step), curveRenders (renders of
// the cached Qt Charts layer per step; 0 means the curves came from the cache).
// Runs on the offscreen platform; compare the CPU column (the machine is shared).
#include "chart/signalchart.h"
#include "document/motiondocument.h"

#include <QApplication>
#include <QEvent>
#include <QPixmap>
#include <QRandomGenerator>
#include <benchmark/benchmark.h>
#include <cmath>
#include <memory>

using namespace mocapcut;

namespace {

std::unique_ptr<MotionDocument> syntheticDocument(int frames)
{
    TakeData data;
    data.name = QStringLiteral("synthetic");
    auto features = std::make_shared<FeatureSignal>();
    features->frameCount = frames;
    features->frameTime = 1.0 / 120.0;
    features->q.resize(size_t(frames));
    features->angles.resize(size_t(frames) * kLimbBoneCount);
    auto detection = std::make_shared<DetectionOutput>();
    detection->filtered.resize(size_t(frames));
    QRandomGenerator rng(7);
    for (int i = 0; i < frames; ++i) {
        const double t = i / 120.0;
        const float smooth = float(6.0 + std::sin(t * 1.3) + 0.5 * std::sin(t * 0.21));
        features->q[size_t(i)] = smooth + float(rng.generateDouble() * 0.1);
        detection->filtered[size_t(i)] = smooth;
        for (int b = 0; b < kLimbBoneCount; ++b)
            features->angles[size_t(i) * kLimbBoneCount + size_t(b)] = float(1.5 + std::sin(t * (0.5 + b * 0.1)));
    }
    // A candidate every ~2.4 s, as the swing detector gives on real takes.
    for (int f = 150; f < frames - 1; f += 250 + int(rng.bounded(100))) {
        Candidate c;
        c.frame = f;
        c.detector = QStringLiteral("swing");
        detection->candidates.push_back(c);
    }
    data.cuts = CutList(frames).withCandidates(detection->candidates);
    data.features = features;
    data.detection = detection;
    return std::make_unique<MotionDocument>(std::move(data));
}

/** Counts the paint events of a widget. */
struct PaintCounter : QObject {
    int paints = 0;
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::Paint)
            ++paints;
        return false;
    }
};

struct Fixture {
    explicit Fixture(int frames)
        : doc(syntheticDocument(frames))
    {
        chart.resize(1600, 320);
        chart.setDocument(doc.get());
        chart.setShowBoneAngles(true);
        chart.show();
        chart.viewport()->installEventFilter(&counter);
        // Settle: the chart's queued layout and scene notifications, then a full paint.
        for (int i = 0; i < 3; ++i) {
            QCoreApplication::processEvents();
            chart.viewport()->repaint();
        }
    }
    /** Paints the whole viewport now. */
    void repaint() { chart.viewport()->repaint(); }
    /** Lets the event loop paint what was marked dirty, as in the editor. */
    void flush() { QCoreApplication::processEvents(); }
    void report(benchmark::State &state, int paints0, int renders0) const
    {
        const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
        state.counters["paints"] = (counter.paints - paints0) / n;
        state.counters["curveRenders"] = (chart.curveRenderCount() - renders0) / n;
        state.counters["cuts"] = doc->cutCount();
    }
    std::unique_ptr<MotionDocument> doc;
    SignalChart chart;
    PaintCounter counter;
};

void BM_ChartZoomRedraw(benchmark::State &state)
{
    Fixture fx(int(state.range(0)));
    const int frames = int(state.range(0));
    int step = 0;
    for (auto _ : state) {
        // Alternate between the whole take and a zoomed window that moves (pan).
        if (step % 2 == 0)
            fx.chart.setVisibleRange(0, frames - 1);
        else
            fx.chart.setVisibleRange(step * 37 % (frames / 2), step * 37 % (frames / 2) + frames / 3);
        fx.repaint();
        ++step;
    }
    state.counters["points"] = fx.chart.filteredPointCount();
}
BENCHMARK(BM_ChartZoomRedraw)->Arg(10'000)->Arg(100'000)->Arg(432'000)->Unit(benchmark::kMillisecond);

/**
 * One step of a cut drag (a function of its own so that callgrind can count just the
 * steps: --toggle-collect='*dragStep*'): 2 frames out and back over 40 frames; at
 * fit-all the cut crosses pixel columns now and then.
 */
[[gnu::noinline]] void dragStep(Fixture &fx, int index, int dragId, int &frame, int step, bool fullRepaint)
{
    MotionDocument &doc = *fx.doc;
    const int target = frame + (step % 40 < 20 ? 2 : -2);
    if (doc.moveCut(frame, doc.clampMoveTarget(index, target), dragId).ok())
        frame = doc.cut(index).frame;
    fx.chart.setPlayheadFrame(frame); // the chart seeks to the dragged cut
    if (fullRepaint)
        fx.repaint();
    fx.flush();
}

void dragSteps(benchmark::State &state, bool fullRepaint)
{
    Fixture fx(int(state.range(0)));
    MotionDocument &doc = *fx.doc;
    const int index = doc.cutCount() / 2;
    int frame = doc.cut(index).frame;
    const int dragId = doc.newDragId();
    int step = 0;
    const int paints0 = fx.counter.paints, renders0 = fx.chart.curveRenderCount();
    for (auto _ : state)
        dragStep(fx, index, dragId, frame, step++, fullRepaint);
    doc.finishDrag(dragId);
    fx.report(state, paints0, renders0);
}

void BM_ChartDragStep(benchmark::State &state) { dragSteps(state, false); }
BENCHMARK(BM_ChartDragStep)->Arg(10'000)->Arg(100'000)->Arg(432'000)->Unit(benchmark::kMillisecond);

void BM_ChartDragStepFullRepaint(benchmark::State &state) { dragSteps(state, true); }
BENCHMARK(BM_ChartDragStepFullRepaint)->Arg(10'000)->Arg(100'000)->Arg(432'000)->Unit(benchmark::kMillisecond);

void BM_ChartPlayheadStep(benchmark::State &state)
{
    Fixture fx(int(state.range(0)));
    int f = 0;
    const int paints0 = fx.counter.paints, renders0 = fx.chart.curveRenderCount();
    for (auto _ : state) {
        fx.chart.setPlayheadFrame(f++ % int(state.range(0)));
        fx.flush();
    }
    fx.report(state, paints0, renders0);
}
BENCHMARK(BM_ChartPlayheadStep)->Arg(10'000)->Arg(432'000)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
