// SPDX-License-Identifier: GPL-3.0-or-later
// Opening a take in the editor (a 432k-frame take <= 3 s, with a progress bar),
// the chart's min/max reduction for 10k -> 432k frames, and the SkeletonView's paint
// time. Run it under xvfb-run (the main window holds an OpenGL view):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/bench_ui_open
// Takes of 10k/100k/432k frames (CMU 14_20 repeated) are made in /tmp with
// scripts/make-long-take.sh on first use. Without a display it falls back to the
// offscreen platform, where the SkeletonView benchmark is skipped.
#include "analysis/bonemap.h"
#include "analysis/detector.h"
#include "chart/seriesreducer.h"
#include "chart/signalchart.h"
#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectio.h"
#include "io/sha256.h"
#include "io/takereader.h"
#include "skeleton/skeletonview.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"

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

#include <sys/resource.h>
#include <time.h>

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

/** CPU seconds of the whole process (every thread) and of the calling thread. */
double processCpu()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double threadCpu()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/** Wall and CPU time of one stage, summed over the benchmark's iterations. */
struct StageClock {
    double wall = 0;
    double cpu = 0;    ///< whole process
    double thread = 0; ///< calling thread only
    QElapsedTimer timer;
    double cpu0 = 0;
    double thread0 = 0;
    void start()
    {
        cpu0 = processCpu();
        thread0 = threadCpu();
        timer.start();
    }
    void stop()
    {
        wall += double(timer.nsecsElapsed()) * 1e-6;
        cpu += (processCpu() - cpu0) * 1e3;
        thread += (threadCpu() - thread0) * 1e3;
    }
    void report(benchmark::State &state, const char *name, bool withThread = false) const
    {
        const double n = double(std::max<int64_t>(1, int64_t(state.iterations())));
        state.counters[std::string(name) + "_ms"] = wall / n;
        state.counters[std::string(name) + "_cpu_ms"] = cpu / n;
        if (withThread)
            state.counters[std::string(name) + "_mainCpu_ms"] = thread / n;
    }
};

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
    // Stages: worker (parse + hash + features + detection, main thread in the dialog's
    // event loop), adopt (Project::addTake and every dock/chart/view taking the document),
    // paint (pending events + the first grab()). Total is the sum.
    StageClock worker, adopt, paint, total;
    for (auto _ : state) {
        state.PauseTiming();
        auto window = std::make_unique<MainWindow>();
        window->documents()->setInteractive(false);
        window->resize(1600, 1000);
        window->show();
        QApplication::processEvents();
        // Project::takeAboutToBeAdded fires when the worker is done, currentDocumentChanged
        // after the window's own handler (connected first) has set every view up.
        const QMetaObject::Connection c1 = QObject::connect(window->documents()->project(), &Project::takeAboutToBeAdded,
                                                            [&] { worker.stop(); adopt.start(); });
        const QMetaObject::Connection c2 = QObject::connect(window->documents(), &DocumentController::currentDocumentChanged,
                                                            [&](MotionDocument *doc) { if (doc) adopt.stop(); });
        state.ResumeTiming();
        total.start();
        worker.start();
        if (!window->documents()->openTakes({path})) {
            state.SkipWithError("openTakes failed");
            break;
        }
        paint.start();
        QApplication::processEvents();
        const QPixmap shot = window->grab();
        benchmark::DoNotOptimize(shot.cacheKey());
        paint.stop();
        total.stop();
        state.PauseTiming();
        QObject::disconnect(c1);
        QObject::disconnect(c2);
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
    worker.report(state, "worker", true);
    adopt.report(state, "adopt", true);
    paint.report(state, "paint", true);
    total.report(state, "total", true);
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

/**
 * The worker's stages one by one (what loadNewTake does in sequence), wall and
 * whole-process CPU each: read = parse on every core with the SHA-256 on a thread of
 * its own beside it; hash = that SHA-256 alone (sha256OfFile, for reference: it is
 * overlapped in read); features = FK + angles + Q; detect = the default detector.
 */
void BM_OpenStages(benchmark::State &state)
{
    const QString path = longTake(int(state.range(0)));
    if (path.isEmpty()) {
        state.SkipWithError("scripts/make-long-take.sh failed");
        return;
    }
    StageClock read, hash, features, detect;
    for (auto _ : state) {
        Take take;
        LoadError error;
        QByteArray sha;
        read.start();
        const bool ok = readTake(path, take, error, {}, {}, &sha);
        read.stop();
        if (!ok || sha.isEmpty()) {
            state.SkipWithError(qPrintable(error.toString()));
            break;
        }
        hash.start();
        benchmark::DoNotOptimize(sha256OfFile(path).size());
        hash.stop();
        QString message;
        features.start();
        const std::shared_ptr<const FeatureSignal> f = featuresForTake(take, std::nullopt, &message);
        features.stop();
        if (!f) {
            state.SkipWithError(qPrintable(message));
            break;
        }
        detect.start();
        const DetectionOutput out = Detector::all().front()->detect(*f, DetectionParams());
        detect.stop();
        benchmark::DoNotOptimize(out.candidates.size());
    }
    read.report(state, "read");
    hash.report(state, "hashAlone");
    features.report(state, "features");
    detect.report(state, "detect");
    state.SetBytesProcessed(state.iterations() * QFileInfo(path).size());
}
BENCHMARK(BM_OpenStages)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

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
    // Warm up: the first frames build shader variants (llvmpipe JITs them on first use).
    for (int i = 0; i < 5; ++i) {
        view.setFrame(i);
        benchmark::DoNotOptimize(view.grabFramebuffer().constBits());
    }
    const double cpu0 = processCpu();
    for (auto _ : state) {
        view.setFrame(frame);
        frame = (frame + 1) % doc->frameCount();
        // Renders the frame now and reads it back (so the time includes the GPU/llvmpipe work).
        const QImage image = view.grabFramebuffer();
        benchmark::DoNotOptimize(image.constBits());
        paintMs += view.lastPaintMs();
    }
    const double n = double(std::max<int64_t>(1, int64_t(state.iterations())));
    state.counters["paintGLms"] = paintMs / n;
    // Every thread of the process: with software GL the rasteriser threads do most of the work.
    state.counters["processCpu_ms"] = (processCpu() - cpu0) * 1e3 / n;
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["msaaSamples"] = view.format().samples(); // 0 expected on llvmpipe
}
BENCHMARK(BM_SkeletonViewFrameStep)->Unit(benchmark::kMillisecond)->UseRealTime();

/**
 * Playback as the user sees it: setFrame, then wait until the view's frame reached the
 * window (frameSwapped): FK + upload + render + composition, no read back.
 */
void BM_SkeletonViewFrameToScreen(benchmark::State &state)
{
    if (QGuiApplication::platformName() == QLatin1String("offscreen")) {
        state.SkipWithError("needs OpenGL: run under xvfb-run");
        return;
    }
    TakeData data;
    LoadError error;
    if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), data, error, false)) {
        state.SkipWithError(qPrintable(error.toString()));
        return;
    }
    static std::unique_ptr<MotionDocument> doc;
    static SkeletonView *view = nullptr; // never destroyed, see BM_SkeletonViewFrameStep
    doc = std::make_unique<MotionDocument>(std::move(data));
    if (!view) {
        view = new SkeletonView;
        view->resize(800, 600);
        view->show();
    }
    view->setTake(doc->skeleton(), &doc->motion(), doc->take().upAxis, detectBoneMap(doc->skeleton()).map);
    view->setGhostFrames(100, 300); // as while dragging a cut: the two ghost poses are drawn too
    if (!view->renderError().isEmpty()) {
        state.SkipWithError(qPrintable(view->renderError()));
        return;
    }
    int swaps = 0;
    const QMetaObject::Connection counting = QObject::connect(view, &QOpenGLWidget::frameSwapped, view, [&] { ++swaps; });
    auto showFrame = [&](int frame) {
        const int before = swaps;
        view->setFrame(frame);
        QElapsedTimer timeout;
        timeout.start();
        while (swaps == before && timeout.elapsed() < 2000)
            QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    };
    for (int i = 0; i < 10; ++i)
        showFrame(200 + i);
    int frame = 0;
    double paintMs = 0;
    const double cpu0 = processCpu();
    for (auto _ : state) {
        showFrame(200 + frame);
        frame = (frame + 4) % std::max(1, doc->frameCount() - 200);
        paintMs += view->lastPaintMs();
    }
    const double n = double(std::max<int64_t>(1, int64_t(state.iterations())));
    state.counters["paintGLms"] = paintMs / n;
    state.counters["processCpu_ms"] = (processCpu() - cpu0) * 1e3 / n;
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    QObject::disconnect(counting);
    view->clear();
}
BENCHMARK(BM_SkeletonViewFrameToScreen)->Unit(benchmark::kMillisecond)->UseRealTime();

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
