// SPDX-License-Identifier: GPL-3.0-or-later
// Loop finder speed: findLoop() on the arm circles of CMU 14_14 (frames 2281-3576, 120 fps),
// a clip of the first N seconds of them (argument: seconds; 10 s is the figure the issue
// asks for, <= 50 ms). Counters: cpu_ms (CPU time per call, the figure to compare on a
// shared machine) and allocs, the heap allocations per call: a fixed handful of buffers
// whatever the clip's length, because the search loops do not allocate.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/loopfinder.h"
#include "io/takereader.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <new>

namespace {
std::atomic<long> gAllocations{0};
}

// Counts every heap allocation of the process (the benchmark is single-threaded).
void *operator new(std::size_t size)
{
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }

using namespace mocapcut;

namespace {

struct Data {
    Take take;
    FeatureSignal features;
};

const Data &data()
{
    static const Data d = [] {
        Data out;
        LoadError error;
        QString why;
        const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh");
        if (!readTake(path, out.take, error) || !computeFeatures(out.take, detectBoneMap(out.take.skeleton).map, out.features, &why)) {
            std::fprintf(stderr, "cannot load 14_14: %s%s\n", qPrintable(error.toString()), qPrintable(why));
            std::abort();
        }
        return out;
    }();
    return d;
}

double cpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

void BM_FindLoop(benchmark::State &state)
{
    const Data &d = data();
    const int first = 2281;
    const int last = std::min(3576, first + static_cast<int>(state.range(0) * 120) - 1);
    double cpu = 0;
    long allocations = 0;
    bool found = true;
    for (auto _ : state) {
        const long a0 = gAllocations.load();
        const double c0 = cpuMs();
        LoopProposal loop = findLoop(d.take, d.features, first, last);
        cpu += cpuMs() - c0;
        allocations += gAllocations.load() - a0;
        found = found && loop.found;
        benchmark::DoNotOptimize(loop);
    }
    if (!found)
        state.SkipWithError("no loop found in the arm circles");
    state.counters["cpu_ms"] = benchmark::Counter(cpu / double(state.iterations()));
    state.counters["allocs"] = benchmark::Counter(double(allocations) / double(state.iterations()));
    state.counters["frames"] = last - first + 1;
}
BENCHMARK(BM_FindLoop)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
