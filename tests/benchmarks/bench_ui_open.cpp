// Opening a take in the editor (issue 7: a 432k-frame take <= 3 s, with a progress bar),
// the chart's min/max reduction for 10k -> 432k frames, and the SkeletonView's paint
// time. Run it under xvfb-run (the main window holds an OpenGL view):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/bench_ui_open
// Takes of 10k/100k/432k frames (CMU 14_20 repeated) are made in /tmp with
// scripts/make-long-take.sh on first use. Without a display it falls back to the
// offscreen platform, where the SkeletonView benchmark is skipped.
#include "analysis/bonemap.h"
#include "chart/seriesreducer.h"
#include "chart/signalchart.h"
#include "document/motiondocument.h"
#include "io/projectloader.h"
#include "mainwindow.h"
#include "skeletonview.h"
#include "app/documentcontroller.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QPixmap>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

using namespace mocapcut;

namespace {

/** /tmp/mocapcut-long-N.bvh, made by scripts/make-long-take.sh when missing. */
QString longTake(int frames)
{
    const QString path = QStringLiteral("/tmp/mocapcut-long-%1.bvh").arg(frames);
    if (!QFileInfo::exists(path)) {
        const QString command = QStringLiteral("sh '" MOCAPCUT_TEST_DATA_DIR "/../../scripts/make-long-take.sh' %1 '" MOCAPCUT_TEST_DATA_DIR
                                               "/cmu/bvh/14_20.bvh' '%2' > /dev/null")
                                    .arg(frames)
                                    .arg(path);
        if (std::system(command.toLocal8Bit().constData()) != 0)
            return {};
    }
    return path;
}

/**
 * File -> editor showing it: DocumentController::openTakes (worker-thread load with the
 * progress dialog: parse, SHA-256, FK + features, detection), then the window's first
 * paint (grab() renders every dock, the chart and the OpenGL view).
 */
void BM_OpenTakeToFirstPaint(benchmark::State &state)
{
    const QString path = longTake(int(state.range(0)));
    if (path.isEmpty()) {
        state.SkipWithError("scripts/make-long-take.sh failed");
        return;
    }
    int cuts = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto window = std::make_unique<MainWindow>();
        window->documents()->setInteractive(false);
        window->resize(1600, 1000);
        window->show();
        QApplication::processEvents();
        state.ResumeTiming();
        if (!window->documents()->openTakes({path})) {
            state.SkipWithError("openTakes failed");
            break;
        }
        QApplication::processEvents();
        const QPixmap shot = window->grab();
        benchmark::DoNotOptimize(shot.cacheKey());
        state.PauseTiming();
        cuts = window->documents()->currentDocument() ? window->documents()->currentDocument()->cutCount() : 0;
        // Close the take, then keep the window: destroying a SkeletonView crashed in its
        // GL-context cleanup (ui/skeletonview.cpp, QOpenGLBuffer::destroy) when this was written.
        window->documents()->newProject();
        window->hide();
        window.release();
        QApplication::processEvents();
        state.ResumeTiming();
    }
    state.counters["frames"] = double(state.range(0));
    state.counters["cuts"] = cuts;
    state.SetBytesProcessed(state.iterations() * QFileInfo(path).size());
}
BENCHMARK(BM_OpenTakeToFirstPaint)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

/** The worker part alone, counting the progress reports the dialog's bar receives. */
void BM_LoadNewTakeWithProgress(benchmark::State &state)
{
    const QString path = longTake(int(state.range(0)));
    if (path.isEmpty()) {
        state.SkipWithError("scripts/make-long-take.sh failed");
        return;
    }
    std::atomic<int> reports{0};
    qint64 lastDone = 0;
    for (auto _ : state) {
        reports = 0;
        TakeData data;
        LoadError error;
        const bool ok = loadNewTake(path, data, error, true, [&](qint64 done, qint64 total) {
            ++reports;
            lastDone = total > 0 ? done * 100 / total : 0;
            return true;
        });
        if (!ok) {
            state.SkipWithError(qPrintable(error.toString()));
            break;
        }
        benchmark::DoNotOptimize(data);
    }
    state.counters["progressReports"] = reports.load();
    state.counters["lastPercent"] = double(lastDone);
    state.SetBytesProcessed(state.iterations() * QFileInfo(path).size());
}
BENCHMARK(BM_LoadNewTakeWithProgress)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

/** A smooth signal with noise, like Q of a take. */
const SeriesReducer &reducer(int frames)
{
    static std::map<int, std::unique_ptr<SeriesReducer>> cache;
    std::unique_ptr<SeriesReducer> &r = cache[frames];
    if (!r) {
        std::vector<float> v(static_cast<size_t>(frames));
        for (int i = 0; i < frames; ++i)
            v[size_t(i)] = float(std::sin(i * 0.01) + 0.3 * std::sin(i * 0.37) + 0.05 * ((i * 7919) % 13));
        r = std::make_unique<SeriesReducer>(std::move(v));
    }
    return *r;
}

/** Chart reduction of the whole take to 1,600 pixels (fit all): cost must not grow with frames. */
void BM_ReduceFitAll(benchmark::State &state)
{
    const SeriesReducer &r = reducer(int(state.range(0)));
    QList<QPointF> out;
    double shift = 0;
    for (auto _ : state) {
        r.reduce(shift, r.size() - 1, 1600, out); // a pan by one frame per step
        shift = shift > 100 ? 0 : shift + 1;
        benchmark::DoNotOptimize(out.data());
    }
    state.SetComplexityN(state.range(0));
    state.counters["points"] = double(out.size());
}
BENCHMARK(BM_ReduceFitAll)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oLogN);

/** Zoomed to a tenth of the take (more visible frames per pixel as the take grows). */
void BM_ReduceZoomTenth(benchmark::State &state)
{
    const SeriesReducer &r = reducer(int(state.range(0)));
    QList<QPointF> out;
    const double width = r.size() / 10.0;
    double first = 0;
    for (auto _ : state) {
        r.reduce(first, first + width, 1600, out);
        first += 37;
        if (first + width >= r.size())
            first = 0;
        benchmark::DoNotOptimize(out.data());
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReduceZoomTenth)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oLogN);

/** For comparison: scanning every visible sample (what the pyramid avoids). */
void BM_ReduceBruteForceFitAll(benchmark::State &state)
{
    const SeriesReducer &r = reducer(int(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(r.reduceBruteForce(0, r.size() - 1, 1600).size());
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReduceBruteForceFitAll)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

/** Building the pyramid when a take is opened. */
void BM_ReducerSetValues(benchmark::State &state)
{
    const std::vector<float> values = reducer(int(state.range(0))).values();
    for (auto _ : state) {
        SeriesReducer r;
        r.setValues(values);
        benchmark::DoNotOptimize(r.size());
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReducerSetValues)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

/** SkeletonView: one playback/drag step (setFrame = FK of the row + repaint), CPU side of paintGL. */
void BM_SkeletonViewFrameStep(benchmark::State &state)
{
    if (QGuiApplication::platformName() == QLatin1String("offscreen")) {
        state.SkipWithError("needs OpenGL: run under xvfb-run");
        return;
    }
    static std::unique_ptr<MotionDocument> doc;
    if (!doc) {
        TakeData data;
        LoadError error;
        if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_20.bvh"), data, error, false)) {
            state.SkipWithError(qPrintable(error.toString()));
            return;
        }
        doc = std::make_unique<MotionDocument>(std::move(data));
    }
    // One view for all runs, never destroyed: destroying a SkeletonView crashed in its
    // GL-context cleanup (ui/skeletonview.cpp, QOpenGLBuffer::destroy) when this was written.
    static SkeletonView *shared = nullptr;
    if (!shared) {
        shared = new SkeletonView;
        shared->resize(800, 600);
        shared->setTake(doc->skeleton(), &doc->motion(), doc->take().upAxis, detectBoneMap(doc->skeleton()).map);
        shared->show();
        QApplication::processEvents();
    }
    SkeletonView &view = *shared;
    if (!view.renderError().isEmpty()) {
        state.SkipWithError(qPrintable(view.renderError()));
        return;
    }
    int frame = 0;
    double paintMs = 0;
    for (auto _ : state) {
        view.setFrame(frame);
        frame = (frame + 1) % doc->frameCount();
        // Renders the frame now and reads it back (so the time includes the GPU/llvmpipe work).
        const QImage image = view.grabFramebuffer();
        benchmark::DoNotOptimize(image.constBits());
        paintMs += view.lastPaintMs();
    }
    state.counters["paintGLms"] = paintMs / double(std::max<int64_t>(1, int64_t(state.iterations())));
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SkeletonViewFrameStep)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    // Keep the benchmark's recent files and layout out of the user's settings.
    QCoreApplication::setOrganizationName(QStringLiteral("MocapCutBench"));
    QCoreApplication::setApplicationName(QStringLiteral("bench_ui_open"));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
