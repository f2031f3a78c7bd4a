// SPDX-License-Identifier: GPL-3.0-or-later
// Export cost of one long take (CMU 13_29, 4593 frames, 38 joints) as a single clip: the
// FBX writer next to the GLB writer, and the FBX key reduction alone (every joint's
// rotation curves of the clip), so its share of the FBX export is visible.
// Run: build/tests/bench_export   (RelWithDebInfo)
#include "io/channelpose.h"
#include "io/curvekeyreduction.h"
#include "io/eulerxyz.h"
#include "io/fbxwriter.h"
#include "io/gltfwriter.h"
#include "io/takereader.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

using namespace mocapcut;

namespace {

const Take &longTake()
{
    static const Take take = [] {
        Take t;
        LoadError error;
        if (!readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), t, error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error.toString()));
            std::exit(1);
        }
        return t;
    }();
    return take;
}

QList<AnimationClip> wholeTake(const Take &take) { return {AnimationClip{QStringLiteral("all"), 0, take.motion.frameCount() - 1}}; }

/** Writes the take as one clip with write, as often as the benchmark asks; the file's size as a counter. */
void writeAs(benchmark::State &state, QByteArray (*write)(const Take &, const QList<AnimationClip> &))
{
    const Take &take = longTake();
    qint64 bytes = 0;
    for (auto _ : state)
        bytes = write(take, wholeTake(take)).size();
    state.counters["bytes"] = double(bytes);
}

void fbx(benchmark::State &state)
{
    writeAs(state, [](const Take &t, const QList<AnimationClip> &clips) { return FbxWriter::toFbx(t.skeleton, t.motion, clips); });
}

void glb(benchmark::State &state)
{
    writeAs(state, [](const Take &t, const QList<AnimationClip> &clips) { return GltfWriter::toGlb(t.skeleton, t.motion, clips); });
}

void rotationKeyReduction(benchmark::State &state)
{
    const Take &take = longTake();
    std::vector<std::vector<Eigen::Vector3f>> curves;
    for (const Joint &joint : take.skeleton.joints()) {
        if (joint.isEndSite)
            continue;
        EulerXyzTracker tracker;
        std::vector<Eigen::Vector3f> e;
        for (int f = 0; f < take.motion.frameCount(); ++f)
            e.push_back((tracker.next(channelRotation(joint, take.motion.row(f)).toRotationMatrix()) * (180.0 / M_PI)).cast<float>());
        curves.push_back(std::move(e));
    }
    size_t keys = 0;
    for (auto _ : state) {
        keys = 0;
        for (const std::vector<Eigen::Vector3f> &c : curves) {
            const std::vector<Eigen::Vector3f> written = quantized(c, 1.0 / 512.0);
            for (const std::vector<int> &k : rotationKeyFramesPerCurve(c, 0.002, &written))
                keys += k.size();
        }
    }
    state.counters["keys"] = double(keys);
}

} // namespace

BENCHMARK(fbx)->Unit(benchmark::kMillisecond);
BENCHMARK(glb)->Unit(benchmark::kMillisecond);
BENCHMARK(rotationKeyReduction)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
