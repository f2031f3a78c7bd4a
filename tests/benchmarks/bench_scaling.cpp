// SPDX-License-Identifier: GPL-3.0-or-later
// Scaling (no quadratic steps). Every benchmark runs over a grid of take
// lengths (10k, 100k, 432k frames) and/or cut counts (100 ... 10,000) and asks Google
// Benchmark to fit the complexity (SetComplexityN + Complexity()), so the "_BigO" line of
// the output shows how the cost grows:
//   - inserting/removing one cut through MotionDocument (undo command + signals) and on a
//     bare CutList, with thousands of cuts already there;
//   - clip lookup (clipAt) with thousands of cuts;
//   - the cut list of a detection (withCandidates: confirmed cuts kept) with thousands of cuts;
//   - re-detection after a parameter change (the slider), SwingDetector alone and through
//     MotionDocument::setDetectionParams (detection + cut-list replacement + undo entry);
// Chart reduction lives in bench_ui_open (it needs mocapcut_ui).
#include "analysis/featureextractor.h"
#include "analysis/swingdetector.h"
#include "document/motiondocument.h"
#include "io/takereader.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>

using namespace mocapcut;

namespace {

/** Features of CMU 14_20 (3,500 frames at 120 fps) tiled to `frames` frames. */
std::shared_ptr<const FeatureSignal> tiledFeatures(int frames)
{
    static FeatureSignal base;
    if (base.frameCount == 0) {
        Take take;
        LoadError error;
        if (!readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_20.bvh"), take, error)
            || !computeFeatures(take, detectBoneMap(take.skeleton).map, base)) {
            std::fprintf(stderr, "cannot compute the features of 14_20: %s\n", qPrintable(error.toString()));
            std::abort();
        }
    }
    static std::map<int, std::shared_ptr<const FeatureSignal>> cache;
    std::shared_ptr<const FeatureSignal> &s = cache[frames];
    if (!s) {
        auto f = std::make_shared<FeatureSignal>();
        f->frameCount = frames;
        f->frameTime = base.frameTime;
        f->boneMap = base.boneMap;
        f->q.resize(size_t(frames));
        f->angles.resize(size_t(frames) * size_t(kLimbBoneCount));
        for (size_t i = 0; i < size_t(frames); ++i) {
            const size_t j = i % size_t(base.frameCount);
            f->q[i] = base.q[j];
            std::copy(base.angles.begin() + std::ptrdiff_t(j * kLimbBoneCount),
                      base.angles.begin() + std::ptrdiff_t((j + 1) * kLimbBoneCount),
                      f->angles.begin() + std::ptrdiff_t(i * kLimbBoneCount));
        }
        s = f;
    }
    return s;
}

/** `cuts` evenly spaced confirmed cuts on a take of `frames` frames (spacing even, so odd frames are free). */
CutList evenCuts(int frames, int cuts)
{
    std::vector<Cut> list;
    const int step = std::max(2, (frames / (cuts + 1)) & ~1);
    for (int i = 1; i <= cuts && i * step < frames; ++i) {
        Cut c;
        c.frame = i * step;
        list.push_back(c);
    }
    return CutList::fromCuts(frames, std::move(list));
}

std::unique_ptr<MotionDocument> document(int frames, int cuts)
{
    TakeData data;
    data.name = QStringLiteral("scaling");
    data.features = tiledFeatures(frames);
    data.cuts = evenCuts(frames, cuts);
    return std::make_unique<MotionDocument>(std::move(data));
}

/** Random odd frames (never on an even-spaced cut). */
std::vector<int> randomOddFrames(int frames, size_t count)
{
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> dist(0, frames / 2 - 1);
    std::vector<int> out(count);
    for (int &f : out)
        f = 2 * dist(rng) + 1;
    return out;
}

const std::vector<int64_t> kFrames{10000, 100000, 432000};
const std::vector<int64_t> kCuts{100, 1000, 4000, 10000};

void frameCutGrid(benchmark::internal::Benchmark *b)
{
    for (int64_t f : kFrames)
        for (int64_t c : kCuts)
            if (c * 4 < f)
                b->Args({f, c});
}

/** One insert + its undo through the document: what clicking "insert cut" costs. */
void BM_DocumentInsertCutUndo(benchmark::State &state)
{
    const int frames = int(state.range(0));
    auto doc = document(frames, int(state.range(1)));
    const std::vector<int> targets = randomOddFrames(frames, 4096);
    size_t k = 0;
    for (auto _ : state) {
        const int f = targets[k++ & 4095];
        if (!doc->insertCut(f).ok()) {
            state.SkipWithError("insertCut refused");
            break;
        }
        doc->undoStack()->undo();
    }
    state.SetComplexityN(state.range(1));
    state.counters["cuts"] = doc->cutCount();
}
BENCHMARK(BM_DocumentInsertCutUndo)->Apply(frameCutGrid)->Complexity();

/** Remove + undo (restore) through the document. */
void BM_DocumentRemoveCutUndo(benchmark::State &state)
{
    const int frames = int(state.range(0));
    auto doc = document(frames, int(state.range(1)));
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> dist(0, doc->cutCount() - 1);
    for (auto _ : state) {
        const int f = doc->cut(dist(rng)).frame;
        if (!doc->removeCut(f).ok()) {
            state.SkipWithError("removeCut refused");
            break;
        }
        doc->undoStack()->undo();
    }
    state.SetComplexityN(state.range(1));
}
BENCHMARK(BM_DocumentRemoveCutUndo)->Apply(frameCutGrid)->Complexity();

/** Building thousands of cuts one insert at a time (each an undo entry): total must grow ~linearly. */
void BM_DocumentInsertManyCuts(benchmark::State &state)
{
    const int frames = 432000;
    const int cuts = int(state.range(0));
    const std::vector<int> targets = randomOddFrames(frames, size_t(cuts) * 2);
    for (auto _ : state) {
        state.PauseTiming();
        auto doc = document(frames, 0);
        state.ResumeTiming();
        int inserted = 0;
        for (size_t i = 0; inserted < cuts && i < targets.size(); ++i)
            inserted += doc->insertCut(targets[i]).ok() ? 1 : 0;
        benchmark::DoNotOptimize(inserted);
        state.PauseTiming();
        doc.reset();
        state.ResumeTiming();
    }
    state.SetComplexityN(cuts);
    state.SetItemsProcessed(state.iterations() * cuts);
}
BENCHMARK(BM_DocumentInsertManyCuts)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->Complexity();

/** Bare model: insert + remove on a CutList. */
void BM_CutListInsertRemove(benchmark::State &state)
{
    const int frames = int(state.range(0));
    CutList list = evenCuts(frames, int(state.range(1)));
    const std::vector<int> targets = randomOddFrames(frames, 4096);
    size_t k = 0;
    for (auto _ : state) {
        Cut c;
        c.frame = targets[k++ & 4095];
        const int index = list.insert(c);
        benchmark::DoNotOptimize(list.remove(index));
    }
    state.SetComplexityN(state.range(1));
}
BENCHMARK(BM_CutListInsertRemove)->Apply(frameCutGrid)->Complexity();

/** Clip lookup at a random frame. */
void BM_ClipAt(benchmark::State &state)
{
    const int frames = int(state.range(0));
    const CutList list = evenCuts(frames, int(state.range(1)));
    const std::vector<int> targets = randomOddFrames(frames, 4096);
    size_t k = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(list.clipAt(targets[k++ & 4095]));
    state.SetComplexityN(state.range(1));
}
BENCHMARK(BM_ClipAt)->Apply(frameCutGrid)->Complexity(benchmark::oLogN);

/** The cut list a re-detection produces, with thousands of confirmed cuts and candidates. */
void BM_CutListWithCandidates(benchmark::State &state)
{
    const int frames = 432000;
    const int cuts = int(state.range(0));
    const CutList list = evenCuts(frames, cuts);
    CandidateList candidates;
    for (int f : randomOddFrames(frames, size_t(cuts))) {
        Candidate c;
        c.frame = f;
        candidates.push_back(c);
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate &a, const Candidate &b) { return a.frame < b.frame; });
    candidates.erase(std::unique(candidates.begin(), candidates.end(), [](const Candidate &a, const Candidate &b) { return a.frame == b.frame; }),
                     candidates.end());
    for (auto _ : state)
        benchmark::DoNotOptimize(list.withCandidates(candidates));
    state.SetComplexityN(cuts);
}
BENCHMARK(BM_CutListWithCandidates)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(40000)->Unit(benchmark::kMicrosecond)->Complexity();

/** Re-detection (filter + extrema + swing rule) with reused buffers, as the slider does. */
void BM_Redetect(benchmark::State &state)
{
    const std::shared_ptr<const FeatureSignal> s = tiledFeatures(int(state.range(0)));
    SwingDetector d;
    DetectionOutput out;
    std::vector<Extremum> scratch;
    DetectionParams p;
    int k = 0;
    for (auto _ : state) {
        p.param = 0.3 + 0.1 * (k++ % 5); // a parameter change per step
        d.detectInto(*s, p, out, scratch);
        benchmark::DoNotOptimize(out.candidates.data());
    }
    state.SetComplexityN(state.range(0));
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["candidates"] = double(out.candidates.size());
}
BENCHMARK(BM_Redetect)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

/**
 * The editor's path for a slider step: MotionDocument::setDetectionParams with redetect
 * (Detector::detect, the new cut list keeping confirmed cuts, one merged undo entry,
 * cutsReplaced signals).
 */
void BM_DocumentSetParamsRedetect(benchmark::State &state)
{
    const int frames = int(state.range(0));
    auto doc = document(frames, 0);
    doc->applyDetection();
    DetectionParams p = doc->detectionParams();
    const int merge = 1;
    int k = 0;
    for (auto _ : state) {
        p.param = 0.3 + 0.1 * (k++ % 5);
        if (!doc->setDetectionParams(p, true, merge).ok()) {
            state.SkipWithError("setDetectionParams refused");
            break;
        }
    }
    doc->finishParamsChange(merge);
    state.SetComplexityN(frames);
    state.SetItemsProcessed(state.iterations() * frames);
    state.counters["cuts"] = doc->cutCount();
    state.counters["undoEntries"] = doc->undoStack()->count();
}
BENCHMARK(BM_DocumentSetParamsRedetect)->Arg(10000)->Arg(100000)->Arg(432000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
