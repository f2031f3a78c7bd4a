// SPDX-License-Identifier: GPL-3.0-or-later
// Peak memory (at most ~3x the float32 channel data) of loading a take and
// computing its features and candidates, as the editor does when it opens a take.
// Not a Google Benchmark loop: one process, one load, so getrusage(RUSAGE_SELF).ru_maxrss
// is the peak of exactly that load. Run it once per take size, e.g.
//   scripts/make-long-take.sh 432000 && build/tests/bench_memory /tmp/mocapcut-long-432000.bvh
// Prints the peak RSS (above the process's baseline) per frame and as a multiple of the
// float32 channel data (frames x channels x 4 bytes); --threads N caps the reader's threads.
// The file's SHA-256 is computed beside the parse as the editor does (--no-hash: without).
#include "analysis/featureextractor.h"
#include "analysis/swingdetector.h"
#include "io/takereader.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace mocapcut;

namespace {

/** Peak resident set size so far, in bytes. */
double peakRss()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) * 1024.0; // kilobytes on Linux
}

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/** A line of /proc/self/status (e.g. "RssAnon"), in bytes; -1 if unavailable. */
double statusBytes(const char *key)
{
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray prefix = QByteArray(key) + ':';
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith(prefix))
            return line.mid(prefix.size()).trimmed().split(' ').value(0).toDouble() * 1024.0;
    return -1;
}

constexpr double kMiB = 1024.0 * 1024.0;

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QString path = QStringLiteral("/tmp/mocapcut-long-432000.bvh");
    ReadLimits limits;
    bool hash = true;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
            limits.maxThreads = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--no-hash") == 0)
            hash = false;
        else
            path = QString::fromLocal8Bit(argv[i]);
    }
    if (!QFileInfo::exists(path)) {
        std::fprintf(stderr, "%s does not exist; build it with scripts/make-long-take.sh 432000\n", qPrintable(path));
        return 1;
    }
    const double baseline = peakRss();
    QElapsedTimer wall;
    wall.start();
    double cpu0 = cpuSeconds();

    Take take;
    LoadError error;
    QByteArray sha;
    if (!readTake(path, take, error, {}, limits, hash ? &sha : nullptr)) {
        std::fprintf(stderr, "%s\n", qPrintable(error.toString()));
        return 1;
    }
    const double loadWall = wall.nsecsElapsed() / 1e9, loadCpu = cpuSeconds() - cpu0;
    const double afterLoad = peakRss();
    const double anonAfterLoad = statusBytes("RssAnon"), fileAfterLoad = statusBytes("RssFile");

    wall.restart();
    cpu0 = cpuSeconds();
    FeatureSignal features;
    QString why;
    if (!computeFeatures(take, detectBoneMap(take.skeleton).map, features, &why)) {
        std::fprintf(stderr, "%s\n", qPrintable(why));
        return 1;
    }
    const DetectionOutput out = SwingDetector().detect(features, DetectionParams());
    const double analysisWall = wall.nsecsElapsed() / 1e9, analysisCpu = cpuSeconds() - cpu0;
    const double afterAnalysis = peakRss();

    const double frames = take.motion.frameCount();
    const double channels = take.motion.channelCount();
    const double channelBytes = frames * channels * sizeof(float);
    const double fileBytes = double(QFileInfo(path).size());
    std::printf("take            %s\n", qPrintable(QFileInfo(path).fileName()));
    std::printf("frames          %.0f x %.0f channels, file %.1f MiB, float32 channel data %.1f MiB\n", frames, channels,
                fileBytes / kMiB, channelBytes / kMiB);
    std::printf("reader threads  %s\n", limits.maxThreads > 0 ? qPrintable(QString::number(limits.maxThreads)) : "one per core");
    std::printf("SHA-256         %s\n", hash ? sha.constData() : "not computed (--no-hash)");
    std::printf("baseline RSS    %.1f MiB (Qt, libraries)\n", baseline / kMiB);
    std::printf("load            %.3f s wall, %.3f s CPU; peak RSS %.1f MiB above baseline (after: anon %.1f MiB, file-backed %.1f MiB)\n",
                loadWall, loadCpu, (afterLoad - baseline) / kMiB, anonAfterLoad / kMiB, fileAfterLoad / kMiB);
    std::printf("features+detect %.3f s wall, %.3f s CPU; %zu candidates\n", analysisWall, analysisCpu, out.candidates.size());
    std::printf("peak RSS        %.1f MiB above baseline = %.0f bytes/frame = %.2f x the float32 channel data (target <= ~3x)\n",
                (afterAnalysis - baseline) / kMiB, (afterAnalysis - baseline) / frames, (afterAnalysis - baseline) / channelBytes);
    std::printf("peak RSS total  %.1f MiB = %.2f x the float32 channel data\n", afterAnalysis / kMiB, afterAnalysis / channelBytes);
    return 0;
}
