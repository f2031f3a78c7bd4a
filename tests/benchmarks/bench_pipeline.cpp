// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's pipeline on a 100,000-frame take built from CMU 14_20: FK + features,
// filter + extrema + rule, parse -> candidates, and re-detection on 432,000 frames
// (an hour at 120 fps, must stay <= 16 ms).
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "analysis/swingdetector.h"
#include "io/takereader.h"

#include <benchmark/benchmark.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>

#include <cstdio>
#include <cstdlib>

using namespace mocapcut;

namespace {

const QString kTake = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_20.bvh");

/** The BVH text of 14_20 with its MOTION rows repeated to `frames` rows (frame 0, the T-pose, once). */
const QByteArray &bigBvh(int frames = 100000)
{
    static QByteArray text;
    if (!text.isEmpty())
        return text;
    QFile f(kTake);
    if (!f.open(QIODevice::ReadOnly))
        std::abort();
    const QByteArray all = f.readAll();
    const int motion = all.indexOf("MOTION");
    const int frameTime = all.indexOf("Frame Time:", motion);
    const int rowsStart = all.indexOf('\n', frameTime) + 1;
    QList<QByteArray> rows = all.mid(rowsStart).split('\n');
    while (!rows.isEmpty() && rows.last().trimmed().isEmpty())
        rows.removeLast();
    text = all.left(motion);
    text += "MOTION\nFrames: " + QByteArray::number(frames) + "\n";
    text += all.mid(frameTime, rowsStart - frameTime);
    text += rows[0] + '\n';
    for (int i = 1; i < frames; ++i)
        text += rows[1 + (i - 1) % (rows.size() - 1)] + '\n';
    return text;
}

const Take &bigTake()
{
    static Take take;
    if (take.motion.frameCount() == 0) {
        LoadError error;
        if (!BvhReader::readData(bigBvh(), QStringLiteral("14_20x"), take, error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error.toString()));
            std::abort();
        }
    }
    return take;
}

const FeatureSignal &bigFeatures()
{
    static FeatureSignal s;
    if (s.frameCount == 0)
        computeFeatures(bigTake(), detectBoneMap(bigTake().skeleton).map, s);
    return s;
}

/** 432,000 frames: the 100k features repeated. */
const FeatureSignal &hourFeatures()
{
    static FeatureSignal s;
    if (s.frameCount == 0) {
        const FeatureSignal &b = bigFeatures();
        s.frameCount = 432000;
        s.frameTime = b.frameTime;
        s.boneMap = b.boneMap;
        s.q.resize(432000);
        s.angles.resize(432000 * size_t(kLimbBoneCount));
        for (size_t i = 0; i < 432000; ++i) {
            const size_t j = i % size_t(b.frameCount);
            s.q[i] = b.q[j];
            std::copy(b.angles.begin() + std::ptrdiff_t(j * kLimbBoneCount),
                      b.angles.begin() + std::ptrdiff_t((j + 1) * kLimbBoneCount),
                      s.angles.begin() + std::ptrdiff_t(i * kLimbBoneCount));
        }
    }
    return s;
}

void BM_ForwardKinematicsAllJoints(benchmark::State &state)
{
    const Take &take = bigTake();
    ForwardKinematics fk(take.skeleton);
    std::vector<Eigen::Vector3f> pos(size_t(take.skeleton.jointCount()));
    int f = 0;
    for (auto _ : state) {
        fk.pose(take.motion.row(f), pos.data());
        benchmark::DoNotOptimize(pos.data());
        f = (f + 1) % take.motion.frameCount();
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematicsAllJoints);

void BM_FkFeatures100k(benchmark::State &state)
{
    const Take &take = bigTake();
    const BoneMap map = detectBoneMap(take.skeleton).map;
    FeatureSignal s;
    for (auto _ : state) {
        computeFeatures(take, map, s);
        benchmark::DoNotOptimize(s.q.data());
    }
    state.SetItemsProcessed(state.iterations() * take.motion.frameCount());
    state.counters["frames"] = take.motion.frameCount();
}
BENCHMARK(BM_FkFeatures100k)->Unit(benchmark::kMillisecond)->UseRealTime();

void redetect(benchmark::State &state, const FeatureSignal &s)
{
    SwingDetector d;
    DetectionOutput out;
    std::vector<Extremum> scratch;
    const DetectionParams p;
    for (auto _ : state) {
        d.detectInto(s, p, out, scratch);
        benchmark::DoNotOptimize(out.candidates.data());
    }
    state.SetItemsProcessed(state.iterations() * s.frameCount);
    state.counters["candidates"] = double(out.candidates.size());
}

void BM_FilterExtremaRule100k(benchmark::State &state) { redetect(state, bigFeatures()); }
BENCHMARK(BM_FilterExtremaRule100k)->Unit(benchmark::kMillisecond);

void BM_Redetect432k(benchmark::State &state) { redetect(state, hourFeatures()); }
BENCHMARK(BM_Redetect432k)->Unit(benchmark::kMillisecond);

void BM_ParseToCandidates100k(benchmark::State &state)
{
    const QByteArray &text = bigBvh();
    for (auto _ : state) {
        Take take;
        LoadError error;
        BvhReader::readData(text, QStringLiteral("14_20x"), take, error);
        const BoneMapResult map = detectBoneMap(take.skeleton);
        FeatureSignal s;
        computeFeatures(take, map.map, s);
        const DetectionOutput out = SwingDetector().detect(s, DetectionParams());
        benchmark::DoNotOptimize(out.candidates.data());
    }
    state.SetItemsProcessed(state.iterations() * 100000);
    state.SetBytesProcessed(state.iterations() * text.size());
}
BENCHMARK(BM_ParseToCandidates100k)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv); // QtConcurrent's pool and translations
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
