// SPDX-License-Identifier: GPL-3.0-or-later
// Detection cost of every registered detector (swing rule, PCA-SVD, PPCA, kernel change
// points) and of the change-point detector's multi-scale option (windowScales = 3) on
// precomputed features, as the editor reruns it while a slider moves: per clip (the real
// take CMU 13_29, 4,593 frames) and per 10,000 frames, plus 100,000 frames for scaling.
// Features are computed once outside the timed loop; docs/EVALUATION.md quotes the numbers.
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/featureextractor.h"
#include "analysis/bonemap.h"
#include "io/takereader.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>
#include <map>

using namespace mocapcut;

namespace {

FeatureSignal loadFeatures(const char *take)
{
    Take t;
    LoadError error;
    const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + QLatin1String(take) + QStringLiteral(".bvh");
    FeatureSignal fs;
    QString why;
    if (!readTake(path, t, error) || !computeFeatures(t, detectBoneMap(t.skeleton).map, fs, &why)) {
        std::fprintf(stderr, "cannot load %s: %s%s\n", take, qPrintable(error.toString()), qPrintable(why));
        std::abort();
    }
    return fs;
}

/**
 * `frames` frames of real motion: the five CMU takes one after another (each without its
 * T-pose frame), repeated, behind one T-pose frame like a cgspeed file.
 */
const FeatureSignal &tiled(int frames)
{
    static std::map<int, FeatureSignal> cache;
    auto it = cache.find(frames);
    if (it != cache.end())
        return it->second;
    std::vector<FeatureSignal> parts;
    for (const char *t : {"13_29", "13_30", "13_31", "14_14", "14_20"})
        parts.push_back(loadFeatures(t));
    FeatureSignal out;
    out.frameTime = parts.front().frameTime;
    out.boneMap = parts.front().boneMap;
    auto append = [&](const FeatureSignal &s, int frame) {
        out.angles.insert(out.angles.end(), s.angles.begin() + static_cast<std::ptrdiff_t>(frame) * kLimbBoneCount,
                          s.angles.begin() + static_cast<std::ptrdiff_t>(frame + 1) * kLimbBoneCount);
        out.q.push_back(s.q[static_cast<size_t>(frame)]);
    };
    append(parts.front(), 0);
    for (size_t p = 0; static_cast<int>(out.q.size()) < frames; p = (p + 1) % parts.size())
        for (int f = 1; f < parts[p].frameCount && static_cast<int>(out.q.size()) < frames; ++f)
            append(parts[p], f);
    out.frameCount = static_cast<int>(out.q.size());
    return cache.emplace(frames, std::move(out)).first->second;
}

const FeatureSignal &take1329()
{
    static const FeatureSignal fs = loadFeatures("13_29");
    return fs;
}

void runDetector(benchmark::State &state, const Detector *detector, const FeatureSignal &fs)
{
    DetectionParams params;
    params.method = detector->id();
    size_t candidates = 0;
    for (auto _ : state) {
        DetectionOutput out = detector->detect(fs, params);
        candidates = out.candidates.size();
        benchmark::DoNotOptimize(out.candidates.data());
    }
    state.counters["frames"] = fs.frameCount;
    state.counters["candidates"] = static_cast<double>(candidates);
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(fs.frameCount) * state.iterations(), benchmark::Counter::kIsRate);
}

/** The change-point detector with its multi-scale option (not the default). */
void runMultiScale(benchmark::State &state, const FeatureSignal &fs)
{
    ChangePointSettings settings;
    settings.windowScales = 3;
    size_t candidates = 0;
    for (auto _ : state) {
        const CandidateList c = ChangePointDetector::detectCuts(fs, settings);
        candidates = c.size();
        benchmark::DoNotOptimize(c.data());
    }
    state.counters["frames"] = fs.frameCount;
    state.counters["candidates"] = static_cast<double>(candidates);
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(fs.frameCount) * state.iterations(), benchmark::Counter::kIsRate);
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    for (const Detector *d : Detector::all()) {
        const std::string id = d->id().toStdString();
        benchmark::RegisterBenchmark(("detect/" + id + "/clip_13_29").c_str(),
                                     [d](benchmark::State &s) { runDetector(s, d, take1329()); })
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("detect/" + id + "/10k_frames").c_str(),
                                     [d](benchmark::State &s) { runDetector(s, d, tiled(10000)); })
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("detect/" + id + "/100k_frames").c_str(),
                                     [d](benchmark::State &s) { runDetector(s, d, tiled(100000)); })
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark("detect/changepoint_scales3/clip_13_29", [](benchmark::State &s) { runMultiScale(s, take1329()); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("detect/changepoint_scales3/10k_frames", [](benchmark::State &s) { runMultiScale(s, tiled(10000)); })
        ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
