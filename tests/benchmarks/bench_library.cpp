// SPDX-License-Identifier: GPL-3.0-or-later
// Proposals of the library detector ("Learned from this project") for a 10-minute take against
// a 1-hour library, as one curated take and as 200 curated takes of 18 s (target <= 2 s on a
// 2-core machine), and the change-point detector on long
// takes (overlapping windows at the full 10-Hz rate). The takes are concatenations of the
// annotated CMU takes (tests/common/concatenatedtakes.h, as scripts/make-concatenated.sh);
// the library is built outside the timed loop (the editor prepares it when a take is curated).
// Also: what showing a take opened from the feature cache costs the GUI thread before its
// motion is read (its chart from the cache).
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "concatenatedtakes.h"
#include "project/projectio.h"
#include "project/takecache.h"
#include "retrieval/labellibrary.h"

#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <QCoreApplication>

using namespace mocapcut;

namespace {

const std::map<QString, testing::AnnotatedTake> &takes()
{
    return testing::annotatedTakes(QStringLiteral(MOCAPCUT_TEST_DATA_DIR));
}

const testing::AnnotatedTake &concatenation(double minutes)
{
    static std::map<double, testing::AnnotatedTake> cache;
    auto it = cache.find(minutes);
    if (it == cache.end())
        it = cache.emplace(minutes, testing::concatenate(takes(), testing::concatenationParts(takes(), minutes))).first;
    return it->second;
}

CuratedTake curated(const testing::AnnotatedTake &t)
{
    CuratedTake c;
    c.features = std::make_shared<FeatureSignal>(t.features);
    c.directions = std::make_shared<std::vector<float>>(t.directions);
    c.boneLengths = t.boneLengths;
    const auto &segs = t.truth.segments;
    c.clipLabels << segs.front().label;
    for (size_t i = 1; i < segs.size(); ++i) {
        c.cuts.push_back(segs[i].start);
        c.clipLabels << segs[i].label;
    }
    return c;
}

/** Frames [first, first + count) of t as a take of its own, its segments clipped to them. */
testing::AnnotatedTake slice(const testing::AnnotatedTake &t, int first, int count)
{
    testing::AnnotatedTake out;
    out.features.frameTime = t.features.frameTime;
    out.features.boneMap = t.features.boneMap;
    out.features.frameCount = count;
    const auto rows = [&](const std::vector<float> &v, int width) {
        return std::vector<float>(v.begin() + static_cast<std::ptrdiff_t>(first) * width, v.begin() + static_cast<std::ptrdiff_t>(first + count) * width);
    };
    out.features.angles = rows(t.features.angles, kLimbBoneCount);
    out.features.q = rows(t.features.q, 1);
    out.directions = rows(t.directions, kBoneDirectionDims);
    out.boneLengths = t.boneLengths;
    for (const GroundTruth::Segment &seg : t.truth.segments)
        if (seg.end >= first && seg.start < first + count)
            out.truth.segments.push_back({std::max(seg.start, first) - first, std::min(seg.end, first + count - 1) - first, seg.label});
    return out;
}

/** The 1-hour concatenation as 200 curated takes of about 18 s each. */
std::vector<CuratedTake> twoHundredTakes()
{
    const testing::AnnotatedTake &hour = concatenation(60);
    constexpr int kTakes = 200;
    std::vector<CuratedTake> out;
    for (int k = 0; k < kTakes; ++k) {
        const int a = static_cast<int>(static_cast<long long>(hour.features.frameCount) * k / kTakes);
        const int b = static_cast<int>(static_cast<long long>(hour.features.frameCount) * (k + 1) / kTakes);
        out.push_back(curated(slice(hour, a, b - a)));
    }
    return out;
}

void BM_ChangePointLongTake(benchmark::State &state)
{
    const testing::AnnotatedTake &t = concatenation(static_cast<double>(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(ChangePointDetector::detectCuts(t.features, ChangePointSettings()));
    state.counters["frames"] = t.features.frameCount;
}
BENCHMARK(BM_ChangePointLongTake)->Arg(16)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

void BM_LibraryProposal10MinAgainst1Hour(benchmark::State &state)
{
    static const LabelLibrary library = LabelLibrary::build({curated(concatenation(60))});
    const testing::AnnotatedTake &take = concatenation(10);
    for (auto _ : state)
        benchmark::DoNotOptimize(library.propose(take.features, take.directions, take.boneLengths));
    state.counters["takeFrames"] = take.features.frameCount;
    state.counters["libraryFrames"] = concatenation(60).features.frameCount;
}
BENCHMARK(BM_LibraryProposal10MinAgainst1Hour)->Unit(benchmark::kMillisecond)->Iterations(3)->MeasureProcessCPUTime()->UseRealTime();

/** A take as long as a curated one (about 18 s) against the hour as 200 takes: what `project add` of a short take costs. */
void BM_LibraryProposal18sAgainst200Takes(benchmark::State &state)
{
    static const LabelLibrary library = LabelLibrary::build(twoHundredTakes());
    static const testing::AnnotatedTake take = slice(concatenation(10), 0, 2160);
    for (auto _ : state)
        benchmark::DoNotOptimize(library.propose(take.features, take.directions, take.boneLengths));
    state.counters["takeFrames"] = take.features.frameCount;
    state.counters["libraryTakes"] = library.takeCount();
}
BENCHMARK(BM_LibraryProposal18sAgainst200Takes)->Unit(benchmark::kMillisecond)->Iterations(10)->MeasureProcessCPUTime()->UseRealTime();

void BM_LibraryProposal10MinAgainst200Takes(benchmark::State &state)
{
    static const LabelLibrary library = LabelLibrary::build(twoHundredTakes());
    const testing::AnnotatedTake &take = concatenation(10);
    for (auto _ : state)
        benchmark::DoNotOptimize(library.propose(take.features, take.directions, take.boneLengths));
    state.counters["takeFrames"] = take.features.frameCount;
    state.counters["libraryTakes"] = library.takeCount();
}
BENCHMARK(BM_LibraryProposal10MinAgainst200Takes)->Unit(benchmark::kMillisecond)->Iterations(3)->MeasureProcessCPUTime()->UseRealTime();

/**
 * TakeLoader::show() of a take without motion: its cached features (bone angles, Q, bone map;
 * section digests checked) and the swing detector's output on them, on the GUI thread. The
 * take is CMU 14_20 (4,645 frames; the library benchmark's takes have 5,000-10,000).
 */
void BM_CachedChartOfATake(benchmark::State &state)
{
    static QTemporaryDir dir;
    static TakeData take;
    static QString file;
    if (file.isEmpty()) {
        LoadError e;
        if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_20.bvh"), take, e)) {
            state.SkipWithError("cannot read 14_20");
            return;
        }
        file = cacheFilePath(dir.path(), take.source.sha256, cacheKeyOf(take));
        if (!writeTakeCache(file, take, nullptr)) {
            state.SkipWithError("cannot write the cache");
            return;
        }
    }
    const Detector *detector = Detector::find(take.params.method);
    for (auto _ : state) {
        CachedTake cached;
        readTakeCache(file, take.source.sha256, cacheKeyOf(take), CacheFeatures, cached, nullptr);
        benchmark::DoNotOptimize(detector->detect(*cached.features, take.params));
    }
    state.counters["frames"] = take.features ? take.features->frameCount : 0;
}
BENCHMARK(BM_CachedChartOfATake)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
