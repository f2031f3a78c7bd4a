// Signal chart redraw cost for takes of 10k, 100k and 432k frames (one hour at
// 120 fps): a full redraw after zoom/pan (reduce + replace + paint) and one step
// of a cut drag (document move + repaint). Runs on the offscreen platform.
#include "chart/signalchart.h"
#include "document/motiondocument.h"

#include <QApplication>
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

struct Fixture {
    explicit Fixture(int frames)
        : doc(syntheticDocument(frames))
    {
        chart.resize(1600, 320);
        chart.setDocument(doc.get());
        chart.setShowBoneAngles(true);
        chart.show();
        QCoreApplication::processEvents();
    }
    void repaint()
    {
        chart.viewport()->repaint();
    }
    std::unique_ptr<MotionDocument> doc;
    SignalChart chart;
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

void BM_ChartDragStep(benchmark::State &state)
{
    Fixture fx(int(state.range(0)));
    MotionDocument &doc = *fx.doc;
    const int index = doc.cutCount() / 2;
    int frame = doc.cut(index).frame;
    const int dragId = doc.newDragId();
    int dir = 1;
    for (auto _ : state) {
        const int target = doc.cutList().clampMoveTarget(index, frame + dir);
        if (target == frame)
            dir = -dir;
        if (doc.moveCut(frame, target, dragId).ok())
            frame = target;
        fx.repaint();
    }
    doc.finishDrag(dragId);
}
BENCHMARK(BM_ChartDragStep)->Arg(10'000)->Arg(100'000)->Arg(432'000)->Unit(benchmark::kMillisecond);

void BM_ChartPlayheadStep(benchmark::State &state)
{
    Fixture fx(int(state.range(0)));
    int f = 0;
    for (auto _ : state) {
        fx.chart.setPlayheadFrame(f++ % int(state.range(0)));
        fx.repaint();
    }
}
BENCHMARK(BM_ChartPlayheadStep)->Arg(432'000)->Unit(benchmark::kMillisecond);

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
