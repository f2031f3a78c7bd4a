// SPDX-License-Identifier: GPL-3.0-or-later
// `mocapcut-cli project stats` on a library of 1,000 curated takes (target <= 1 s): reading the
// project file and scoring every take's proposal record against its curated cuts and labels
// (library/proposalstats), with no motion and no feature cache. The project is made here, as
// scripts/make-library.sh makes its takes: 5,000-10,000 frames at 120 fps, a cut about every 6 s,
// each proposal a few frames to a second off the curated cuts, with a missed and an extra cut
// and a label per clip. MOCAPCUT_STATS_PROJECT=PATH keeps the file there, to time the CLI on it:
//   MOCAPCUT_STATS_PROJECT=/tmp/stats-1000.mocapcut build/tests/bench_projectstats
//   time build/app/mocapcut-cli project stats /tmp/stats-1000.mocapcut --json > /dev/null
#include "library/proposalstats.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

using namespace mocapcut;

namespace {

const QStringList kLabels{QStringLiteral("JumpJack"), QStringLiteral("Twist"), QStringLiteral("ArmCircle"),
                          QStringLiteral("KneeRaise"), QStringLiteral("Squat"), QStringLiteral("Jog")};

/** Take i of the library: curated cuts every ~6 s, and what a detector proposed for it. */
TakeData libraryTake(int i)
{
    TakeData t;
    t.name = QStringLiteral("take-%1").arg(i + 1, 4, 10, QLatin1Char('0'));
    const int frames = 5000 + (i * 7919) % 5001;
    t.source.absolutePath = QStringLiteral("/nonexistent/library/%1.bvh").arg(t.name);
    t.source.frameCount = frames;
    std::vector<Cut> cuts;
    for (int f = 700 + (i * 37) % 200; f < frames - 200; f += 650 + (f * 13 + i) % 200)
        cuts.push_back({f, CutState::Confirmed, {}});
    std::vector<ClipAttributes> clips(cuts.size() + 1);
    for (size_t c = 0; c < clips.size(); ++c)
        clips[c].label = kLabels[static_cast<int>((c + static_cast<size_t>(i)) % kLabels.size())];
    ProposalRecord &p = t.proposal;
    p.method = i % 3 == 0 ? QStringLiteral("changepoint") : QStringLiteral("library");
    p.frameTime = 1.0 / 120.0;
    int first = 0;
    for (size_t c = 0; c < cuts.size(); ++c) {
        if (c == 2)
            continue; // missed: one insert
        const int proposed = cuts[c].frame + static_cast<int>((c * 31 + static_cast<size_t>(i)) % 121) - 60;
        p.cuts.push_back(proposed);
        p.labels.push_back({first, proposed - 1, clips[c].label, 0.8});
        first = proposed;
        if (c == 4)
            p.cuts.push_back(proposed + 300); // extra: one delete
    }
    std::sort(p.cuts.begin(), p.cuts.end());
    t.cuts = CutList::fromCuts(frames, std::move(cuts), std::move(clips));
    return t;
}

QString libraryFile()
{
    static QTemporaryDir dir;
    static QString path;
    if (path.isEmpty()) {
        path = qEnvironmentVariable("MOCAPCUT_STATS_PROJECT");
        if (path.isEmpty())
            path = dir.filePath(QStringLiteral("stats-1000.mocapcut"));
        std::vector<TakeData> takes;
        for (int i = 0; i < 1000; ++i)
            takes.push_back(libraryTake(i));
        ProjectContent content;
        for (const TakeData &t : takes)
            content.takes.push_back(&t);
        QString why;
        if (!ProjectWriter::writeFile(content, path, &why))
            qFatal("%s", qPrintable(why));
    }
    return path;
}

void BM_ProjectStats1000Takes(benchmark::State &state)
{
    const QString path = libraryFile();
    ProjectProposalStats stats;
    for (auto _ : state) {
        ProjectData data;
        LoadError error;
        if (!ProjectReader::readFile(path, data, error))
            qFatal("%s", qPrintable(error.toString()));
        std::vector<const TakeData *> takes;
        for (const TakeData &t : data.takes)
            takes.push_back(&t);
        stats = proposalStatsOf(takes);
        benchmark::DoNotOptimize(stats);
    }
    state.counters["curatedTakes"] = stats.curatedTakes;
    state.counters["curatedCuts"] = stats.pooled.curatedCuts;
    state.counters["edits"] = stats.pooled.edits();
}
BENCHMARK(BM_ProjectStats1000Takes)->Unit(benchmark::kMillisecond)->Iterations(5)->MeasureProcessCPUTime()->UseRealTime();

/** The scoring alone (the project file already read): what the editor's view recomputes after an edit. */
void BM_ScoreOnly1000Takes(benchmark::State &state)
{
    ProjectData data;
    LoadError error;
    if (!ProjectReader::readFile(libraryFile(), data, error))
        qFatal("%s", qPrintable(error.toString()));
    std::vector<const TakeData *> takes;
    for (const TakeData &t : data.takes)
        takes.push_back(&t);
    for (auto _ : state)
        benchmark::DoNotOptimize(proposalStatsOf(takes));
}
BENCHMARK(BM_ScoreOnly1000Takes)->Unit(benchmark::kMillisecond)->Iterations(20)->MeasureProcessCPUTime()->UseRealTime();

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
