// SPDX-License-Identifier: GPL-3.0-or-later
// Project save/load and clip export: a library of the five CMU BVH takes in
// tests/data with their detected cuts and labels, the same with thousands of cuts, and
// clip export of 13_29 and of a 100,000-frame take (14_20 repeated, built in /tmp).
#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectexport.h"
#include "project/projectio.h"
#include "io/clipexporter.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);
const QStringList kTakes{QStringLiteral("13_29"), QStringLiteral("13_30"), QStringLiteral("13_31"), QStringLiteral("14_14"),
                         QStringLiteral("14_20")};

QTemporaryDir &scratch()
{
    static QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/mocapcut-bench-project-XXXXXX"));
    return dir;
}

TakeData loadOrDie(const QString &path)
{
    TakeData data;
    LoadError error;
    if (!loadNewTake(path, data, error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error.toString()));
        std::abort();
    }
    return data;
}

/** Gives every clip a label so the project and manifest carry real text. */
void labelClips(MotionDocument &doc)
{
    static const QStringList labels{QStringLiteral("walk"), QStringLiteral("run"), QStringLiteral("kick"), QStringLiteral("punch")};
    for (int i = 0; i < doc.clipCount(); ++i)
        doc.setClipLabel(i, labels[i % labels.size()]);
}

qint64 sourceBytes()
{
    qint64 bytes = 0;
    for (const QString &t : kTakes)
        bytes += QFileInfo(kData + QStringLiteral("/cmu/bvh/") + t + QStringLiteral(".bvh")).size();
    return bytes;
}

/** The five takes with candidates as cuts and labelled clips. */
Project &library()
{
    static Project project;
    if (project.takeCount() == 0) {
        for (const QString &t : kTakes) {
            const int index = project.addTake(loadOrDie(kData + QStringLiteral("/cmu/bvh/") + t + QStringLiteral(".bvh")));
            labelClips(*project.take(index));
        }
    }
    return project;
}

/** 14_20 with a cut every `step` frames (3,500+ cuts for step 2). */
Project &denseProject(int step)
{
    static std::map<int, std::unique_ptr<Project>> projects;
    std::unique_ptr<Project> &p = projects[step];
    if (!p) {
        p = std::make_unique<Project>();
        TakeData data = loadOrDie(kData + QStringLiteral("/cmu/bvh/14_20.bvh"));
        std::vector<Cut> cuts;
        for (int f = step; f < data.take.motion.frameCount(); f += step) {
            Cut c;
            c.frame = f;
            cuts.push_back(c);
        }
        data.cuts = CutList::fromCuts(data.take.motion.frameCount(), std::move(cuts));
        labelClips(*p->take(p->addTake(std::move(data))));
    }
    return *p;
}

void BM_ProjectSave5Takes(benchmark::State &state)
{
    Project &project = library();
    const QString path = scratch().filePath(QStringLiteral("library.mocapcut"));
    QString error;
    for (auto _ : state) {
        if (!saveProject(project, path, &error)) {
            state.SkipWithError(qPrintable(error));
            break;
        }
        project.take(0)->setClipLabel(0, QStringLiteral("walk%1").arg(state.iterations() % 2)); // modified again
    }
    int cuts = 0;
    for (const MotionDocument *d : project.takes())
        cuts += d->cutCount();
    state.counters["cuts"] = cuts;
    state.counters["fileBytes"] = double(QFileInfo(path).size());
}
BENCHMARK(BM_ProjectSave5Takes)->Unit(benchmark::kMillisecond);

void BM_ProjectSaveDenseCuts(benchmark::State &state)
{
    Project &project = denseProject(int(state.range(0)));
    const QString path = scratch().filePath(QStringLiteral("dense%1.mocapcut").arg(state.range(0)));
    QString error;
    for (auto _ : state) {
        if (!saveProject(project, path, &error)) {
            state.SkipWithError(qPrintable(error));
            break;
        }
        project.take(0)->setClipLabel(0, QStringLiteral("walk%1").arg(state.iterations() % 2));
    }
    state.counters["cuts"] = project.take(0)->cutCount();
    state.counters["fileBytes"] = double(QFileInfo(path).size());
}
// A cut every 100, 10 and 2 frames: 34, 349 and 1,749 cuts; time per cut should stay flat.
BENCHMARK(BM_ProjectSaveDenseCuts)->Arg(100)->Arg(10)->Arg(2)->Unit(benchmark::kMillisecond);

/** JSON only (no source files): what reading a project file itself costs. */
void BM_ProjectReadFileDenseCuts(benchmark::State &state)
{
    Project &project = denseProject(int(state.range(0)));
    const QString path = scratch().filePath(QStringLiteral("densereader%1.mocapcut").arg(state.range(0)));
    QString error;
    if (!saveProject(project, path, &error)) {
        state.SkipWithError(qPrintable(error));
        return;
    }
    for (auto _ : state) {
        ProjectData data;
        LoadError loadError;
        if (!ProjectReader::readFile(path, data, loadError)) {
            state.SkipWithError(qPrintable(loadError.toString()));
            break;
        }
        benchmark::DoNotOptimize(data);
    }
    state.counters["cuts"] = project.take(0)->cutCount();
}
BENCHMARK(BM_ProjectReadFileDenseCuts)->Arg(100)->Arg(10)->Arg(2)->Unit(benchmark::kMillisecond);

/** Reopening the library: project JSON + every source parsed, hashed, features, chart detection. */
void BM_ProjectLoad5Takes(benchmark::State &state)
{
    Project &project = library();
    const QString path = scratch().filePath(QStringLiteral("library-load.mocapcut"));
    QString error;
    if (!saveProject(project, path, &error)) {
        state.SkipWithError(qPrintable(error));
        return;
    }
    for (auto _ : state) {
        LoadedProject loaded;
        LoadError loadError;
        if (!loadProject(path, loaded, loadError)) {
            state.SkipWithError(qPrintable(loadError.toString()));
            break;
        }
        benchmark::DoNotOptimize(loaded);
    }
    state.SetBytesProcessed(state.iterations() * sourceBytes());
}
BENCHMARK(BM_ProjectLoad5Takes)->Unit(benchmark::kMillisecond)->UseRealTime();

void exportDocument(benchmark::State &state, const MotionDocument &doc)
{
    qint64 bytes = 0;
    int iteration = 0;
    for (auto _ : state) {
        const QString out = scratch().filePath(QStringLiteral("export-%1-%2").arg(doc.name()).arg(iteration++ % 2));
        QDir(out).removeRecursively();
        const ExportResult r = exportDocument(doc, out);
        if (!r.ok()) {
            state.SkipWithError(qPrintable(r.error));
            break;
        }
        state.PauseTiming();
        bytes = 0;
        for (QDirIterator it(out, {QStringLiteral("*.bvh")}, QDir::Files); it.hasNext();)
            bytes += QFileInfo(it.next()).size();
        state.ResumeTiming();
    }
    state.SetBytesProcessed(state.iterations() * bytes);
    state.SetItemsProcessed(state.iterations() * doc.frameCount());
    state.counters["clips"] = doc.clipCount();
}

void BM_ClipExport13_29(benchmark::State &state) { exportDocument(state, *library().take(0)); }
BENCHMARK(BM_ClipExport13_29)->Unit(benchmark::kMillisecond);

/** The 100,000-frame take (14_20 repeated) with its candidates as cuts. */
void BM_ClipExport100k(benchmark::State &state)
{
    static std::unique_ptr<MotionDocument> doc;
    if (!doc) {
        const QString path = scratch().filePath(QStringLiteral("long100k.bvh"));
        const QString script = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/../../scripts/make-long-take.sh");
        const QString command = QStringLiteral("sh '%1' 100000 '%2' '%3' > /dev/null").arg(script, kData + QStringLiteral("/cmu/bvh/14_20.bvh"), path);
        if (std::system(command.toLocal8Bit().constData()) != 0) {
            state.SkipWithError("scripts/make-long-take.sh failed");
            return;
        }
        doc = std::make_unique<MotionDocument>(loadOrDie(path));
        labelClips(*doc);
    }
    exportDocument(state, *doc);
}
BENCHMARK(BM_ClipExport100k)->Unit(benchmark::kMillisecond)->Iterations(3);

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
