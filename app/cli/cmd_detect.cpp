// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli detect FILE...: cut candidates of one or more takes.
#include "clicache.h"
#include "clicommand.h"
#include "clitake.h"
#include "textcolumns.h"

#include "analysis/bonedirections.h"
#include "analysis/bonemap.h"
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/featureextractor.h"
#include "library/cachedlibrary.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "io/takeformat.h"
#include "io/takereader.h"
#include "retrieval/detectorchooser.h"
#include "retrieval/labellibrary.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMutex>
#include <QThread>
#include <QThreadPool>
#include <QWaitCondition>

#include <algorithm>
#include <optional>
#include <vector>

namespace mocapcut::cli {
namespace {

QString kindId(Candidate::Kind kind)
{
    switch (kind) {
    case Candidate::Kind::Maximum: return QStringLiteral("max");
    case Candidate::Kind::Minimum: return QStringLiteral("min");
    case Candidate::Kind::Score: return QStringLiteral("score");
    }
    return {};
}

/** The kind in the table, in the language of the messages (the JSON keeps kindId()). */
QString kindName(Candidate::Kind kind)
{
    switch (kind) {
    case Candidate::Kind::Maximum: return QCoreApplication::translate("Cli", "max", "detect table: a maximum of the signal");
    case Candidate::Kind::Minimum: return QCoreApplication::translate("Cli", "min", "detect table: a minimum of the signal");
    case Candidate::Kind::Score: return QCoreApplication::translate("Cli", "score", "detect table: a cut scored by a detector");
    }
    return {};
}

/** Only the swing rule's extrema have swings: a scored cut (change points, PCA, the library) has none. */
bool hasSwings(const Candidate &c)
{
    return c.kind != Candidate::Kind::Score;
}

struct Result {
    QString file;
    int frames = 0;
    double frameTime = 0;
    DetectionParams params;
    CandidateList candidates;
    std::optional<std::vector<ProposedClip>> clips; ///< the library detector's labelled clips
    bool samePerformer = false;                     ///< the library holds curated takes of this take's performer
    double loadMs = 0;
    double analysisMs = 0;
};

QJsonObject toJson(const Result &r)
{
    QJsonArray candidates;
    for (const Candidate &c : r.candidates) {
        QJsonObject o;
        o[QStringLiteral("frame")] = c.frame;
        o[QStringLiteral("time")] = tidy(c.frame * r.frameTime);
        o[QStringLiteral("kind")] = kindId(c.kind);
        if (hasSwings(c)) {
            o[QStringLiteral("swingLeft")] = tidy(c.swingLeft);
            o[QStringLiteral("swingRight")] = tidy(c.swingRight);
        }
        o[QStringLiteral("ratio")] = tidy(c.ratio);
        if (c.kind == Candidate::Kind::Score)
            o[QStringLiteral("score")] = tidy(c.score);
        candidates.append(o);
    }
    QJsonObject params;
    params[QStringLiteral("param")] = r.params.param;
    params[QStringLiteral("cutoffHz")] = r.params.cutoffHz;
    params[QStringLiteral("minGapSeconds")] = r.params.minGapSeconds;
    QJsonObject timing;
    timing[QStringLiteral("loadMs")] = tidy(r.loadMs);
    timing[QStringLiteral("analysisMs")] = tidy(r.analysisMs);
    QJsonObject out;
    out[QStringLiteral("file")] = r.file;
    out[QStringLiteral("frames")] = r.frames;
    out[QStringLiteral("frameTime")] = r.frameTime;
    out[QStringLiteral("method")] = r.params.method;
    out[QStringLiteral("params")] = params;
    out[QStringLiteral("candidates")] = candidates;
    if (r.clips) {
        QJsonArray clips;
        for (const ProposedClip &c : *r.clips) {
            QJsonObject o;
            o[QStringLiteral("first")] = c.first;
            o[QStringLiteral("last")] = c.last;
            o[QStringLiteral("label")] = c.label.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(c.label);
            o[QStringLiteral("confidence")] = tidy(c.confidence);
            clips.append(o);
        }
        out[QStringLiteral("clips")] = clips;
        out[QStringLiteral("samePerformer")] = r.samePerformer;
    }
    out[QStringLiteral("timing")] = timing;
    return out;
}

QString toTable(const Result &r)
{
    QString text = QCoreApplication::translate("Cli", "%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidate(s)", nullptr,
                                               int(r.candidates.size())) // int(): lupdate 6.4 skips translate() with static_cast<> here
                       .arg(QFileInfo(r.file).fileName())
                       .arg(r.frames)
                       .arg(r.frameTime > 0 ? 1.0 / r.frameTime : 0.0, 0, 'g', 4)
                       .arg(r.params.method)
                       .arg(r.params.param)
                       .arg(r.params.cutoffHz)
                 + QLatin1Char('\n');
    if (r.clips) {
        for (const ProposedClip &c : *r.clips)
            text += QCoreApplication::translate("Cli", "clip %1-%2: %3 (confidence %4)")
                        .arg(c.first)
                        .arg(c.last)
                        .arg(c.label.isEmpty() ? QCoreApplication::translate("Cli", "unknown") : c.label)
                        .arg(c.confidence, 0, 'f', 2)
                    + QLatin1Char('\n');
    }
    text += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "frame"), 7))
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "time s"), 8))
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "kind"), 5))
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "swing L"), 8))
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "swing R"), 8))
                .arg(cli::padToWidth(QCoreApplication::translate("Cli", "ratio"), 6));
    const QString noSwing = QStringLiteral("%1").arg(QStringLiteral("\u2014"), 8);
    for (const Candidate &c : r.candidates)
        text += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                    .arg(c.frame, 7)
                    .arg(c.frame * r.frameTime, 8, 'f', 3)
                    .arg(cli::padToWidth(kindName(c.kind), 5))
                    .arg(hasSwings(c) ? QStringLiteral("%1").arg(c.swingLeft, 8, 'f', 3) : noSwing)
                    .arg(hasSwings(c) ? QStringLiteral("%1").arg(c.swingRight, 8, 'f', 3) : noSwing)
                    .arg(c.ratio, 6, 'f', 3);
    text += QCoreApplication::translate("Cli", "load %1 ms, analysis %2 ms").arg(r.loadMs, 0, 'f', 1).arg(r.analysisMs, 0, 'f', 1)
            + QLatin1Char('\n');
    return text;
}

/**
 * Expands directories among the arguments into the takes (every TakeFormat suffix) below them
 * (recursively, sorted by path so the order is reproducible); files are kept as given.
 */
QStringList expandInputs(const QStringList &args)
{
    QStringList files;
    for (const QString &arg : args)
        files << (QFileInfo(arg).isDir() ? takeFilesBelow(arg) : QStringList{arg});
    return files;
}

/** What one batch job produced: the text for stdout, or the error lines for stderr. */
struct JobOutput {
    QByteArray out;
    QString err;
};

/**
 * One take, run on a worker thread. Errors are returned instead of printed so lines of
 * different takes never interleave. readerThreads 1 when several takes run at once
 * (they already fill the cores), 0 (one per core) for one take at a time.
 */
/** What every take of one `detect` run is analysed and printed with. */
struct DetectRequest {
    DetectionParams params;
    const Detector *detector = nullptr;
    std::optional<BoneMapNames> boneMap;  ///< --bone-map, else the automatic map
    bool json = false;
    bool jsonLines = false;
    const LabelLibrary *library = nullptr;  ///< --method library: the curated takes
    int animation = 0;                      ///< --animation: which animation of each file
};

JobOutput detectOne(const QString &path, const DetectRequest &request, int readerThreads)
{
    const DetectionParams &params = request.params;
    const bool json = request.json, jsonLines = request.jsonLines;
    JobOutput job;
    Result r;
    r.file = path;
    r.params = params;
    QElapsedTimer timer;
    timer.start();
    Take take;
    LoadError loadError;
    ReadLimits limits;
    limits.maxThreads = readerThreads;
    if (!readTake(path, take, loadError, {}, limits, nullptr, request.animation)) {
        job.err = loadError.toString() + QLatin1Char('\n');
        return job;
    }
    r.loadMs = timer.nsecsElapsed() / 1e6;
    timer.restart();
    const BoneMapResult map = request.boneMap ? boneMapFromNames(take.skeleton, *request.boneMap) : detectBoneMap(take.skeleton);
    if (!map.ok()) {
        job.err = QCoreApplication::translate("Cli", "%1: %2\n").arg(path, map.message);
        return job;
    }
    FeatureSignal features;
    QString featureError;
    if (!computeFeatures(take, map.map, features, &featureError)) {
        job.err = QCoreApplication::translate("Cli", "%1: %2\n").arg(path, featureError);
        return job;
    }
    if (request.library) {
        const LibraryProposal proposal = request.library->propose(features, computeBoneDirections(take, map.map), restBoneLengths(take, map.map));
        r.candidates = libraryCandidates(proposal);
        r.clips = proposal.clips;
        r.samePerformer = proposal.samePerformer;
        if (proposal.labelledFromOtherPerformersOnly())
            job.err += labelsFromOtherPerformersNote({QFileInfo(path).fileName()});
    } else {
        r.candidates = request.detector->detect(features, params).candidates;
    }
    r.analysisMs = timer.nsecsElapsed() / 1e6;
    r.frames = take.motion.frameCount();
    r.frameTime = take.motion.frameTime();
    if (!json)
        job.out = toTable(r).toUtf8();
    else if (jsonLines)
        job.out = QJsonDocument(toJson(r)).toJson(QJsonDocument::Compact) + '\n';
    else
        job.out = QJsonDocument(toJson(r)).toJson(QJsonDocument::Indented);
    return job;
}

/**
 * The takes run on a private pool of `jobs` threads (1 without --jobs). Results are
 * printed in INPUT order (a finished take waits until all earlier ones are printed), so
 * the output is the same whatever the number of jobs. With progress, the line
 * "[k/n] name" goes to stderr in completion order; a failing take's error lines go to
 * stderr either way, before its progress line.
 */
int runBatch(const QStringList &files, int jobs, bool progress, const DetectRequest &request)
{
    const bool json = request.json;
    const int n = static_cast<int>(files.size());
    QList<std::optional<JobOutput>> results(n); // indexed like files
    QMutex mutex;
    QWaitCondition finished;
    int done = 0;
    QThreadPool pool;
    pool.setMaxThreadCount(jobs);
    for (int i = 0; i < n; ++i) {
        pool.start([&, i] {
            JobOutput job = detectOne(files[i], request, jobs == 1 ? 0 : 1);
            QMutexLocker lock(&mutex);
            ++done;
            QString err = job.err;
            if (progress)
                err += QStringLiteral("[%1/%2] %3\n").arg(done).arg(n).arg(QFileInfo(files[i]).fileName());
            writeErr(err);
            std::fflush(stderr);
            results[i] = std::move(job);
            finished.wakeAll();
        });
    }
    int exitCode = ExitOk;
    bool firstTable = true;
    for (int i = 0; i < n; ++i) {
        JobOutput job;
        {
            QMutexLocker lock(&mutex);
            while (!results[i])
                finished.wait(&mutex);
            job = std::move(*results[i]);
            results[i].reset(); // release the text early in a long batch
        }
        if (job.out.isEmpty()) {
            exitCode = ExitBadInput;
            continue;
        }
        if (!json && !firstTable)
            writeOut(QByteArrayLiteral("\n"));
        writeOut(job.out);
        std::fflush(stdout);
        firstTable = false;
    }
    pool.waitForDone();
    return exitCode;
}

class DetectCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("detect"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Detect cut candidates (readable table, or JSON with --json / --jsonl).");
    }
    QString synopsis() const override { return QStringLiteral("FILE..."); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("FILE"),
                                     QCoreApplication::translate("Cli", "One or more takes (%1) or folders of them. A file that cannot be read is reported on stderr and skipped (exit code 2).").arg(takeSuffixList()),
                                     QStringLiteral("FILE..."));
        addDetectionOptions(parser, MethodChoice::OneOrLibrary);
        addBoneMapOption(parser);
        addAnimationOption(parser);
        parser.addOption(QCommandLineOption(QStringLiteral("library"),
                                            QCoreApplication::translate("Cli", "The project whose curated takes (confirmed cuts, labelled clips) the proposals learn from: with --method library, or without --method to use the detector they favour."),
                                            QStringLiteral("PROJECT")));
        addCacheOptions(parser, false);
        parser.addOption(QCommandLineOption(QStringLiteral("json"),
                                            QCoreApplication::translate("Cli", "Print JSON: one indented object for one file, one object per line for several.")));
        parser.addOption(QCommandLineOption(QStringLiteral("jsonl"),
                                            QCoreApplication::translate("Cli", "Print JSON Lines: one compact object per file and line.")));
        parser.addOption(QCommandLineOption(QStringLiteral("jobs"),
                                            QCoreApplication::translate("Cli", "Process N takes in parallel (0 = one per core) with a progress line per take on stderr; results stay in input order."),
                                            QStringLiteral("N")));
    }
    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "detect needs at least one FILE"));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params, MethodChoice::OneOrLibrary))
            return code;
        std::optional<LabelLibrary> library;
        std::vector<CuratedTake> curated;
        const bool automatic = !parser.isSet(QStringLiteral("method")) && parser.isSet(QStringLiteral("library"));
        if (params.method == QLatin1String(kLibraryMethodId) || automatic) {
            if (!parser.isSet(QStringLiteral("library")))
                return usageError(QCoreApplication::translate("Cli", "--method library needs --library PROJECT"));
            // The curated takes come from the project's feature cache: none of them is parsed.
            ProjectCacheOptions options;
            if (const int code = cacheOptionsFromParser(parser, options))
                return code;
            CachedProject cache;
            if (!openCachedForCli(QFileInfo(parser.value(QStringLiteral("library"))).absoluteFilePath(), options, cache))
                return ExitBadInput;
            curated = cachedCuratedTakes(cache);
            if (automatic) {
                // No --method: the detector the project's curated takes favour (leave-one-take-out).
                const DetectorChoice choice = automaticChoiceForCli(cache, curated);
                params.method = choice.method;
                if (!parser.isSet(QStringLiteral("param")))
                    params.param = choice.param;
            }
        }
        if (params.method == QLatin1String(kLibraryMethodId)) {
            library = LabelLibrary::build(curated);
            if (library->isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: no curated take (confirmed cuts and labelled clips) to learn from; "
                                                            "using the change-point detector")
                             .arg(parser.value(QStringLiteral("library")))
                         + QLatin1Char('\n'));
                library.reset();
                params.method = QString::fromLatin1(ChangePointDetector::kId);
            }
        }
        const Detector *detector = Detector::find(params.method);
        const QStringList files = expandInputs(context.files);
        if (files.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "no takes (%1) found in %2").arg(takeSuffixList(), context.files.join(QLatin1String(", "))));
        const bool jsonLines = parser.isSet(QStringLiteral("jsonl")) || (parser.isSet(QStringLiteral("json")) && files.size() > 1);
        const bool json = jsonLines || parser.isSet(QStringLiteral("json"));
        int jobs = 1;
        const bool progress = parser.isSet(QStringLiteral("jobs"));
        if (progress) {
            bool ok = false;
            jobs = parser.value(QStringLiteral("jobs")).toInt(&ok);
            if (!ok || jobs < 0 || jobs > 256)
                return usageError(QCoreApplication::translate("Cli", "--jobs must be a whole number from 0 to 256, not '%1'")
                                      .arg(parser.value(QStringLiteral("jobs"))));
            if (jobs == 0)
                jobs = std::max(1, QThread::idealThreadCount());
        }
        DetectRequest request{params, detector, std::nullopt, json, jsonLines, library ? &*library : nullptr};
        if (const int code = boneMapFromOptions(parser, request.boneMap))
            return code;
        if (const int code = animationFromOptions(parser, request.animation))
            return code;
        return runBatch(files, jobs, progress, request);
    }
};

const CliRegistration<DetectCommand> registration;

} // namespace
} // namespace mocapcut::cli
