// SPDX-License-Identifier: GPL-3.0-or-later
// The Takes panel at library scale: 10,000 takes of 600-1,200 frames (as
// scripts/make-library.sh makes them: one round in ten curated with eight labelled clips,
// the rest proposed by the library with suggested labels and their confidences). Measures,
// in ms: listing the project in the panel (TakeListModel::setProject), filtering (text,
// label, state, two words, clearing the filter), sorting by a column, the progress line and
// "Next Take to Review" (the Time column; set-up is not timed). Target: filtering 10,000
// takes <= 100 ms.
//   QT_QPA_PLATFORM=offscreen build/tests/bench_ui_takebrowser
#include "document/project.h"
#include "library/takesummary.h"
#include "panels/takefilterproxy.h"
#include "panels/takelistmodel.h"
#include "panels/takespanel.h"
#include "panels/takesview.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>

#include <cstdio>
#include <memory>

using namespace mocapcut;

namespace {

constexpr int kTakes = 10000;
const char *const kLabels[] = {"JumpJack", "Twist", "KneeRaise", "Squat", "Jog", "ArmCircle", "ToeTouch", "SideBend"};

/** Take i of the library: its frames, eight clips, curated or proposed. */
TakeData libraryTake(int i)
{
    TakeData d;
    d.name = QStringLiteral("take-%1").arg(i + 1, 5, 10, QLatin1Char('0'));
    const int frames = 600 + (i * 7919) % 601;
    d.source.frameCount = frames;
    d.source.relativePath = QStringLiteral("subject%1/%2.bvh").arg(i % 5 + 13).arg(d.name);
    d.source.absolutePath = QStringLiteral("/library/") + d.source.relativePath;
    d.featureCacheFile = QStringLiteral("/library/cache/%1.mcfeat").arg(i);  // "has features" for isCurated()
    const bool curated = (i / 5) % 10 == 0;
    std::vector<Cut> cuts;
    std::vector<ClipAttributes> clips(8);
    for (int k = 1; k < 8; ++k) {
        Cut c;
        c.frame = k * frames / 8;
        c.state = curated ? CutState::Confirmed : CutState::Candidate;
        cuts.push_back(c);
    }
    for (int k = 0; k < 8; ++k)
        if (curated)
            clips[static_cast<size_t>(k)].label = QLatin1String(kLabels[(i + k) % 8]);
    d.cuts = CutList::fromCuts(frames, std::move(cuts), std::move(clips));
    d.proposal.method = QStringLiteral("library");
    d.proposal.frameTime = 1.0 / 120.0;
    for (int k = 0; k < 8; ++k)
        d.proposal.labels.push_back({k * frames / 8, (k + 1) * frames / 8 - 1, QLatin1String(kLabels[(i + k) % 8]),
                                     0.3 + 0.7 * ((i * 31 + k * 17) % 100) / 100.0});
    return d;
}

struct Library {
    Project project;
    Library()
    {
        for (int i = 0; i < kTakes; ++i)
            project.addTake(libraryTake(i));
    }
};

Library &library()
{
    static Library l;
    return l;
}

/** The measured step only (the set-up around it is not timed): the benchmark's Time column. */
void report(benchmark::State &state, double ms)
{
    state.SetIterationTime(ms / 1000.0);
}

void BM_ListProject(benchmark::State &state)
{
    Project &p = library().project;
    for (auto _ : state) {
        TakesPanel panel;
        QElapsedTimer t;
        t.start();
        panel.view()->setProject(&p);
        const QString progress = panel.progressText();
        report(state, double(t.nsecsElapsed()) / 1e6);
        benchmark::DoNotOptimize(progress);
        panel.view()->setProject(nullptr);
    }
}

void BM_Filter(benchmark::State &state, const char *text)
{
    TakesPanel panel;
    panel.view()->setProject(&library().project);
    int shown = 0;
    for (auto _ : state) {
        QElapsedTimer t;
        t.start();
        panel.view()->setFilterText(QString::fromUtf8(text));
        shown = panel.view()->filterProxy()->rowCount();
        const double ms = double(t.nsecsElapsed()) / 1e6;
        panel.view()->setFilterText(QString());
        report(state, ms);
    }
    state.counters["shown"] = shown;
    panel.view()->setProject(nullptr);
}

void BM_ClearFilter(benchmark::State &state)
{
    TakesPanel panel;
    panel.view()->setProject(&library().project);
    for (auto _ : state) {
        panel.view()->setFilterText(QStringLiteral("JumpJack"));
        QElapsedTimer t;
        t.start();
        panel.view()->setFilterText(QString());
        report(state, double(t.nsecsElapsed()) / 1e6);
    }
    panel.view()->setProject(nullptr);
}

void BM_Sort(benchmark::State &state, int column)
{
    TakesPanel panel;
    panel.view()->setProject(&library().project);
    for (auto _ : state) {
        QElapsedTimer t;
        t.start();
        panel.view()->sortByColumn(column, Qt::AscendingOrder);
        report(state, double(t.nsecsElapsed()) / 1e6);
        panel.view()->sortByColumn(-1, Qt::AscendingOrder);
    }
    panel.view()->setProject(nullptr);
}

void BM_NextTakeToReview(benchmark::State &state)
{
    TakesPanel panel;
    panel.view()->setProject(&library().project);
    for (auto _ : state) {
        QElapsedTimer t;
        t.start();
        MotionDocument *next = panel.view()->nextTakeToReview();
        report(state, double(t.nsecsElapsed()) / 1e6);
        benchmark::DoNotOptimize(next);
    }
    panel.view()->setProject(nullptr);
}

} // namespace

BENCHMARK(BM_ListProject)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_Filter, name, "take-01")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Filter, label, "jumpjack")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Filter, folder, "subject14")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Filter, state, "uncurated")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Filter, twoWords, "curated twist")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Filter, nothing, "zzz")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK(BM_ClearFilter)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
BENCHMARK_CAPTURE(BM_Sort, confidence, int(TakeListModel::ConfidenceColumn))->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_Sort, name, int(TakeListModel::NameColumn))->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);
BENCHMARK(BM_NextTakeToReview)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    library();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
