// SPDX-License-Identifier: GPL-3.0-or-later
// Parse throughput of the BVH reader: a ~100,000-frame take built in memory
// from the rows of CMU 14_20, parsed on one core and on all cores, next to a bare
// std::from_chars scan of the same numbers (the practical upper bound).
// Run: build-<you>/tests/bench_parse   (RelWithDebInfo; MB/s = bytes_per_second)
#include "io/bvhwriter.h"
#include "io/takereader.h"

#include <QBuffer>
#include <QFile>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>

using namespace mocapcut;

namespace {

constexpr int targetFrames = 100000;

struct BigTake {
    QByteArray text;
    qsizetype motionStart = 0; ///< first row
};

const BigTake &bigTake()
{
    static const BigTake take = [] {
        QFile f(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_20.bvh"));
        if (!f.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "cannot read %s\n", qPrintable(f.fileName()));
            std::exit(1);
        }
        const QByteArray source = f.readAll();
        const qsizetype timeLine = source.indexOf("Frame Time:");
        const qsizetype rowsStart = source.indexOf('\n', timeLine) + 1;
        const QList<QByteArray> rows = source.mid(rowsStart).trimmed().split('\n');
        QByteArray header = QString::fromLatin1(source.left(rowsStart))
                                .replace(QRegularExpression(QStringLiteral("Frames:\\s*\\d+")),
                                         QStringLiteral("Frames: %1").arg(targetFrames))
                                .toLatin1();
        BigTake t;
        t.text = header;
        t.motionStart = header.size();
        t.text.reserve(header.size() + source.size() * (targetFrames / rows.size() + 1));
        for (int i = 0; i < targetFrames; ++i) {
            t.text += rows[i % rows.size()]; // keeps the file's CRLF endings
            t.text += '\n';
        }
        return t;
    }();
    return take;
}

void parse(benchmark::State &state, int threads)
{
    const BigTake &big = bigTake();
    ReadLimits limits;
    limits.maxThreads = threads;
    for (auto _ : state) {
        Take take;
        LoadError error;
        if (!BvhReader::readData(big.text, QStringLiteral("big.bvh"), take, error, {}, limits)) {
            state.SkipWithError(qPrintable(error.toString()));
            break;
        }
        if (take.motion.frameCount() != targetFrames) {
            state.SkipWithError("wrong frame count");
            break;
        }
        benchmark::DoNotOptimize(take.motion.data().data());
    }
    state.SetBytesProcessed(state.iterations() * big.text.size());
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()) * targetFrames, benchmark::Counter::kIsRate);
    state.counters["MB"] = double(big.text.size()) / 1e6;
}

void BM_ParseSingleThread(benchmark::State &state)
{
    parse(state, 1);
}

void BM_ParseAllCores(benchmark::State &state)
{
    parse(state, 0);
}

/** The floor: from_chars over the same rows, summing, nothing stored or checked. */
void BM_FromCharsBaseline(benchmark::State &state)
{
    const BigTake &big = bigTake();
    const char *begin = big.text.constData() + big.motionStart;
    const char *end = big.text.constData() + big.text.size();
    for (auto _ : state) {
        float sum = 0;
        const char *p = begin;
        while (p < end) {
            while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
                ++p;
            if (p >= end)
                break;
            float v = 0;
            const auto r = std::from_chars(p, end, v);
            sum += v;
            p = r.ptr == p ? p + 1 : r.ptr;
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetBytesProcessed(state.iterations() * (end - begin));
}

/** readFile on the same take saved to disk: the file is mapped, not copied. */
void BM_ReadFileAllCores(benchmark::State &state)
{
    const BigTake &big = bigTake();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("big.bvh"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(big.text) != big.text.size()) {
        state.SkipWithError("cannot write the temporary file");
        return;
    }
    f.close();
    for (auto _ : state) {
        Take take;
        LoadError error;
        if (!BvhReader::readFile(path, take, error)) {
            state.SkipWithError(qPrintable(error.toString()));
            break;
        }
        benchmark::DoNotOptimize(take.motion.data().data());
    }
    state.SetBytesProcessed(state.iterations() * big.text.size());
}

/** Clip export speed: the whole 100k-frame take written as BVH (bytes = output size). */
void BM_WriteAllFrames(benchmark::State &state)
{
    const BigTake &big = bigTake();
    Take take;
    LoadError error;
    if (!BvhReader::readData(big.text, QStringLiteral("big.bvh"), take, error)) {
        state.SkipWithError(qPrintable(error.toString()));
        return;
    }
    QByteArray storage;
    storage.reserve(big.text.size() + (big.text.size() >> 2));
    qint64 bytes = 0;
    for (auto _ : state) {
        storage.resize(0); // keeps the capacity, so the device does not reallocate
        QBuffer buffer(&storage);
        buffer.open(QIODevice::WriteOnly);
        if (!BvhWriter::write(buffer, take.skeleton, take.motion)) {
            state.SkipWithError("write failed");
            break;
        }
        bytes = storage.size();
    }
    state.SetBytesProcessed(state.iterations() * bytes);
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()) * take.motion.frameCount(), benchmark::Counter::kIsRate);
}

} // namespace

// Wall-clock rates (what a user waits for) ...
BENCHMARK(BM_FromCharsBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ParseSingleThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ParseAllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadFileAllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteAllFrames)->Unit(benchmark::kMillisecond)->UseRealTime();
// ... and CPU-time rates, which stay meaningful when other jobs share the two cores.
// For the parallel parse this is the CPU of all threads together (the cost per core).
BENCHMARK(BM_FromCharsBaseline)->Name("BM_FromCharsBaseline/cpu")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseSingleThread)->Name("BM_ParseSingleThread/cpu")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAllCores)->Name("BM_ParseAllCores/process_cpu")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_ReadFileAllCores)->Name("BM_ReadFileAllCores/process_cpu")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
