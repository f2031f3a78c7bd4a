// Similar-motion search speed: a 20-take library of 5,000-frame takes (120 fps) built from
// the real CMU takes, queried with a 2-second clip (jumping jacks of 13_29). Wall-clock time
// (the search uses every core through QtConcurrent); docs/EVALUATION.md quotes the numbers.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "io/takereader.h"
#include "retrieval/bandeddtw.h"
#include "retrieval/queryenvelope.h"
#include "retrieval/similaritysearch.h"

#include <benchmark/benchmark.h>

#include <QRandomGenerator>

#include <cstdio>
#include <cstdlib>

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
    // Take 1 starts with 13_29 at frame 1: frames 100..339 are 2 s of jumping jacks.
    const SimilarityQuery query{0, 100, 339};
    size_t found = 0;
    for (auto _ : state) {
        const auto matches = search.run(query, options);
        found = matches.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["matches"] = static_cast<double>(found);
    state.counters["takes"] = lib.takeCount();
}
BENCHMARK(BM_Search20x5000)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

/** Without any pruning (every window's full DTW): what the lower bound and early abandoning save. */
void BM_Search20x5000NoPruning(benchmark::State &state)
{
    const SimilarityLibrary &lib = library20();
    SimilaritySearch search(lib);
    SearchOptions options;
    options.topK = 1000000;  // the threshold never tightens
    options.maxOverlap = 1.0;
    const SimilarityQuery query{0, 100, 339};
    for (auto _ : state)
        benchmark::DoNotOptimize(search.run(query, options));
}
BENCHMARK(BM_Search20x5000NoPruning)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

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

} // namespace

BENCHMARK_MAIN();
