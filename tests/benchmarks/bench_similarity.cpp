// SPDX-License-Identifier: GPL-3.0-or-later
// Similar-motion search speed: a 20-take library of 5,000-frame takes (120 fps) built from
// the real CMU takes, queried with a 2-second clip (jumping jacks of 13_29). Wall-clock time
// (the search uses every core through QtConcurrent) and, since the machine is shared, the
// counter cpu_ms: CPU time of the whole process (all threads) per search. docs/EVALUATION.md
// quotes the numbers. Arguments: top K, method (0 = subsequence, 1 = windows).
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "io/takereader.h"
#include "retrieval/bandeddtw.h"
#include "retrieval/queryenvelope.h"
#include "retrieval/similaritysearch.h"
#include "retrieval/subsequencedtw.h"

#include <benchmark/benchmark.h>

#include <QRandomGenerator>

#include <cstdio>
#include <cstdlib>
#include <ctime>

using namespace mocapcut;

namespace {

std::vector<FeatureSignal> loadAll()
{
    std::vector<FeatureSignal> out;
    for (const char *name : {"13_29", "13_30", "13_31", "14_14", "14_20"}) {
        Take t;
        LoadError error;
        const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh");
        FeatureSignal fs;
        QString why;
        if (!readTake(path, t, error) || !computeFeatures(t, detectBoneMap(t.skeleton).map, fs, &why)) {
            std::fprintf(stderr, "cannot load %s: %s%s\n", name, qPrintable(error.toString()), qPrintable(why));
            std::abort();
        }
        out.push_back(std::move(fs));
    }
    return out;
}

/**
 * Take k of the library: 5,000 frames of real motion, the five CMU takes one after
 * another starting at a different take and offset for every k, behind a T-pose frame.
 */
std::shared_ptr<FeatureSignal> libraryTake(const std::vector<FeatureSignal> &parts, int k, int frames)
{
    auto out = std::make_shared<FeatureSignal>();
    out->frameTime = parts.front().frameTime;
    out->boneMap = parts.front().boneMap;
    auto append = [&](const FeatureSignal &s, int f) {
        out->angles.insert(out->angles.end(), s.angles.begin() + static_cast<std::ptrdiff_t>(f) * kLimbBoneCount,
                           s.angles.begin() + static_cast<std::ptrdiff_t>(f + 1) * kLimbBoneCount);
        out->q.push_back(s.q[static_cast<size_t>(f)]);
    };
    append(parts.front(), 0);
    size_t p = static_cast<size_t>(k) % parts.size();
    int f = 1 + (k * 733) % 1500;
    while (static_cast<int>(out->q.size()) < frames) {
        if (f >= parts[p].frameCount) {
            p = (p + 1) % parts.size();
            f = 1;
        }
        append(parts[p], f++);
    }
    out->frameCount = frames;
    return out;
}

/** CPU time of the whole process (every thread), in milliseconds. */
double processCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

const SimilarityLibrary &library20()
{
    static const SimilarityLibrary lib = [] {
        const std::vector<FeatureSignal> parts = loadAll();
        SimilarityLibrary l;
        for (int k = 0; k < 20; ++k)
            l.addTake(QStringLiteral("take %1").arg(k + 1), libraryTake(parts, k, 5000), CutList(5000));
        l.prepare();
        return l;
    }();
    return lib;
}

void BM_Search20x5000(benchmark::State &state)
{
    const SimilarityLibrary &lib = library20();
    SimilaritySearch search(lib);
    SearchOptions options;
    options.topK = static_cast<int>(state.range(0));
    options.method = state.range(1) == 0 ? SearchMethod::Subsequence : SearchMethod::Windows;
    // Take 1 starts with 13_29 at frame 1: frames 100..339 are 2 s of jumping jacks.
    const SimilarityQuery query{0, 100, 339};
    size_t found = 0;
    const double cpu0 = processCpuMs();
    for (auto _ : state) {
        const auto matches = search.run(query, options);
        found = matches.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["cpu_ms"] = benchmark::Counter(processCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
    state.counters["matches"] = static_cast<double>(found);
    state.counters["takes"] = lib.takeCount();
}
BENCHMARK(BM_Search20x5000)->ArgNames({"top", "method"})->Args({10, 0})->Args({50, 0})->Args({10, 1})->Args({50, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

/** A whole-segment query (13_29's jumping jacks, 3.9 s, searched by one period) and a 10-s non-cyclic one. */
void BM_SearchLongQuery20x5000(benchmark::State &state)
{
    const SimilarityLibrary &lib = library20();
    SimilaritySearch search(lib);
    SearchOptions options;
    const SimilarityQuery query{0, 1, static_cast<int>(state.range(0))};
    const double cpu0 = processCpuMs();
    for (auto _ : state)
        benchmark::DoNotOptimize(search.run(query, options));
    state.counters["cpu_ms"] = benchmark::Counter(processCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SearchLongQuery20x5000)->ArgName("last")->Arg(468)->Arg(1200)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

/** Without any pruning (every candidate's full DTW): what the thresholds save. */
void BM_Search20x5000NoPruning(benchmark::State &state)
{
    const SimilarityLibrary &lib = library20();
    SimilaritySearch search(lib);
    SearchOptions options;
    options.topK = 1000000;  // the threshold never tightens
    options.maxOverlap = 1.0;
    options.method = state.range(0) == 0 ? SearchMethod::Subsequence : SearchMethod::Windows;
    const SimilarityQuery query{0, 100, 339};
    const double cpu0 = processCpuMs();
    for (auto _ : state)
        benchmark::DoNotOptimize(search.run(query, options));
    state.counters["cpu_ms"] = benchmark::Counter(processCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Search20x5000NoPruning)->ArgName("method")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

/** Preparing the library (down-sampling and normalisation of 100,000 frames). */
void BM_PrepareLibrary20x5000(benchmark::State &state)
{
    const std::vector<FeatureSignal> parts = loadAll();
    std::vector<std::shared_ptr<FeatureSignal>> takes;
    for (int k = 0; k < 20; ++k)
        takes.push_back(libraryTake(parts, k, 5000));
    for (auto _ : state) {
        SimilarityLibrary l;
        for (int k = 0; k < 20; ++k)
            l.addTake(QString(), takes[static_cast<size_t>(k)], CutList(5000));
        l.prepare();
        benchmark::DoNotOptimize(l.takeCount());
    }
}
BENCHMARK(BM_PrepareLibrary20x5000)->Unit(benchmark::kMillisecond)->UseRealTime();

/** One banded DTW of a 24-sample query against a 24-sample window (16 dims). */
void BM_BandedDtw24(benchmark::State &state)
{
    QRandomGenerator rng(1);
    std::vector<float> a(24 * 16), b(24 * 16);
    for (float &x : a)
        x = float(rng.generateDouble());
    for (float &x : b)
        x = float(rng.generateDouble());
    BandedDtw dtw;
    const DtwBand band = DtwBand::make(24, 24, 0.15);
    for (auto _ : state)
        benchmark::DoNotOptimize(dtw.cost(a.data(), b.data(), 16, band));
}
BENCHMARK(BM_BandedDtw24);

void BM_LbKeogh24(benchmark::State &state)
{
    QRandomGenerator rng(2);
    std::vector<float> a(24 * 16), b(24 * 16);
    for (float &x : a)
        x = float(rng.generateDouble());
    for (float &x : b)
        x = float(rng.generateDouble());
    const QueryEnvelope env(a.data(), 16, DtwBand::make(24, 24, 0.15));
    for (auto _ : state)
        benchmark::DoNotOptimize(env.lowerBound(b.data()));
}
BENCHMARK(BM_LbKeogh24);

/** One subsequence-DTW pass of a 24-sample query over a 500-sample take (16 dims): one take of the library. */
void BM_SubsequenceDtw24x500(benchmark::State &state)
{
    QRandomGenerator rng(3);
    std::vector<float> a(24 * 16), b(500 * 16), cost(500);
    std::vector<int> start(500);
    for (float &x : a)
        x = float(rng.generateDouble());
    for (float &x : b)
        x = float(rng.generateDouble());
    SubsequenceDtw dtw;
    for (auto _ : state) {
        dtw.align(a.data(), 24, b.data(), 500, 16, cost.data(), start.data());
        benchmark::DoNotOptimize(cost.data());
    }
}
BENCHMARK(BM_SubsequenceDtw24x500)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
