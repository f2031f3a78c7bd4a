// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli evaluate: detection accuracy against human segmentations (the protocol of docs/EVALUATION.md),
// the same numbers as ../shared/tools/score_cuts.py, plus timing and the edits a user needs
// to reach the ground truth.
#include "clicommand.h"
#include "clitake.h"
#include "evaluatecrossvalidation.h"
#include "evaluatelibrary.h"
#include "evaluationplot.h"
#include "textcolumns.h"

#include "analysis/bonedirections.h"
#include "analysis/detector.h"
#include "analysis/swingdetector.h"
#include "analysis/evaluation.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <map>

namespace mocapcut::cli {
namespace {

/** Detection time is the best of this many runs: the machine may be busy with other work. */
constexpr int kTimingRuns = 3;

/** One detector on one take. */
struct TakeRun {
    QString take;
    QString file;
    QString method;
    int frames = 0;
    double frameTime = 0;
    double analysisMs = 0;
    std::vector<int> candidates;
    std::vector<float> filtered;
    std::vector<MatchResult> results; ///< per tolerance
};

/** Pooled over takes for one detector. */
struct Pooled {
    std::vector<MatchCounts> counts;    ///< per tolerance
    std::vector<EditCount> fromCandidates, fromEmpty;
    double totalMs = 0;
    qint64 totalFrames = 0;
    int takes = 0;
};

struct Options {
    std::vector<const Detector *> detectors;
    DetectionParams params;
    std::vector<double> tolerances;
    double dragTolerance = kDefaultDragToleranceSeconds;
    bool json = false;
    QString plotPath;
    bool crossValidate = false;
    bool settingsGrid = false;
    bool library = false; ///< --method library (leave-one-take-out only)
};

struct Job {
    GroundTruth truth;
    QString takePath; ///< empty when the take was not found
};

QJsonObject editsJson(const EditCount &e)
{
    return QJsonObject{{QStringLiteral("deletes"), e.deletes},
                       {QStringLiteral("inserts"), e.inserts},
                       {QStringLiteral("drags"), e.drags},
                       {QStringLiteral("total"), e.total()}};
}

QJsonObject countsJson(double tol, const MatchCounts &c, const EditCount &fromDet, const EditCount &fromEmpty)
{
    QJsonObject o;
    o[QStringLiteral("tolerance")] = tol;
    o[QStringLiteral("matched")] = c.matched;
    o[QStringLiteral("detected")] = c.detected;
    o[QStringLiteral("true")] = c.truth;
    o[QStringLiteral("precision")] = c.precision();
    o[QStringLiteral("recall")] = c.recall();
    o[QStringLiteral("f1")] = c.f1();
    o[QStringLiteral("meanAbsOffsetSeconds")] = c.matched > 0 ? QJsonValue(c.meanAbsOffsetSeconds()) : QJsonValue();
    o[QStringLiteral("editsFromCandidates")] = editsJson(fromDet);
    o[QStringLiteral("editsFromEmpty")] = editsJson(fromEmpty);
    return o;
}

/** Loads a take once, runs every selected detector on its features, matches at every tolerance. */
bool evaluateTake(const Job &job, const Options &opt, std::vector<TakeRun> &runs)
{
    Take take;
    if (!loadTake(job.takePath, take))
        return false;
    FeatureSignal features;
    if (!computeTakeFeatures(job.takePath, take, features))
        return false;
    for (const Detector *d : opt.detectors) {
        DetectionParams params = opt.params;
        params.method = d->id();
        TakeRun run;
        run.take = job.truth.take;
        run.file = job.takePath;
        run.method = d->id();
        run.frames = take.motion.frameCount();
        run.frameTime = take.motion.frameTime();
        DetectionOutput out;
        for (int i = 0; i < kTimingRuns; ++i) {
            QElapsedTimer timer;
            timer.start();
            out = d->detect(features, params);
            const double ms = timer.nsecsElapsed() / 1e6;
            run.analysisMs = i == 0 ? ms : std::min(run.analysisMs, ms);
        }
        for (const Candidate &c : out.candidates)
            run.candidates.push_back(c.frame);
        run.filtered = std::move(out.filtered);
        for (double tol : opt.tolerances)
            run.results.push_back(matchCuts(job.truth, run.candidates, tol));
        runs.push_back(std::move(run));
    }
    return true;
}

QString pct(double v)
{
    return QString::number(100.0 * v, 'f', 1);
}

QString tableHeader()
{
    return QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10\n")
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "method"), -12))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "tol s"), 6))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "P %"), 6))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "R %"), 6))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "F1 %"), 6))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "match/det/true"), 15))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "|off| s"), 8))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "edits"), 6))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "by hand"), 8))
        .arg(cli::padToWidth(QCoreApplication::translate("Cli", "ms/clip"), 8));
}

QString tableLine(const QString &method, double tol, const MatchCounts &c, const EditCount &det, const EditCount &empty, double ms)
{
    return QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10\n")
        .arg(method, -12)
        .arg(tol, 6, 'f', 2)
        .arg(pct(c.precision()), 6)
        .arg(pct(c.recall()), 6)
        .arg(pct(c.f1()), 6)
        .arg(QStringLiteral("%1/%2/%3").arg(c.matched).arg(c.detected).arg(c.truth), 15)
        .arg(c.matched > 0 ? QString::number(c.meanAbsOffsetSeconds(), 'f', 3) : QStringLiteral("-"), 8)
        .arg(det.total(), 6)
        .arg(empty.total(), 8)
        .arg(ms, 8, 'f', 2);
}

QString textReport(const std::vector<TakeRun> &runs, const std::map<QString, Pooled> &pooled, const Options &opt,
                   const QStringList &missing)
{
    QString out;
    QString lastTake;
    for (const TakeRun &run : runs) {
        if (run.take != lastTake) {
            if (!lastTake.isEmpty())
                out += QLatin1Char('\n');
            out += QCoreApplication::translate("Cli", "%1 (%2): %3 frames, %4 s, %n true cut(s)", nullptr,
                                               run.results.empty() ? 0 : run.results.front().counts.truth)
                       .arg(run.take, QFileInfo(run.file).fileName())
                       .arg(run.frames)
                       .arg(run.frames * run.frameTime, 0, 'f', 1)
                   + QLatin1Char('\n');
            out += tableHeader();
            lastTake = run.take;
        }
        for (size_t t = 0; t < opt.tolerances.size(); ++t) {
            const MatchResult &r = run.results[t];
            out += tableLine(run.method, opt.tolerances[t], r.counts, r.editsFromCandidates(opt.dragTolerance), r.editsFromEmpty(),
                             run.analysisMs);
        }
        QStringList frames;
        for (int f : run.candidates)
            frames << QString::number(f);
        out += QCoreApplication::translate("Cli", "  %1 candidates: %2\n").arg(run.method, frames.join(QLatin1Char(' ')));
    }
    for (const QString &m : missing)
        out += QCoreApplication::translate("Cli", "%1: no take found; its cuts count as missed\n").arg(m);
    if (runs.empty())
        return out;
    out += QLatin1Char('\n') + QCoreApplication::translate("Cli", "pooled over %n take(s) (edits: to reach the ground truth from the candidates; by hand: from an empty timeline)", nullptr,
                                                           pooled.begin()->second.takes)
           + QLatin1Char('\n');
    out += tableHeader().trimmed() + QStringLiteral(" %1\n").arg(cli::padToWidth(QCoreApplication::translate("Cli", "ms/10k frames"), 13));
    for (const Detector *d : opt.detectors) {
        const Pooled &p = pooled.at(d->id());
        const double msPerClip = p.takes > 0 ? p.totalMs / p.takes : 0.0;
        const double msPer10k = p.totalFrames > 0 ? p.totalMs * 10000.0 / p.totalFrames : 0.0;
        for (size_t t = 0; t < opt.tolerances.size(); ++t)
            out += tableLine(d->id(), opt.tolerances[t], p.counts[t], p.fromCandidates[t], p.fromEmpty[t], msPerClip).chopped(1)
                   + QStringLiteral(" %1\n").arg(msPer10k, 13, 'f', 2);
    }
    return out;
}

QJsonObject jsonReport(const std::vector<TakeRun> &runs, const std::map<QString, Pooled> &pooled, const Options &opt,
                       const QStringList &missing)
{
    QJsonArray takes;
    for (const TakeRun &run : runs) {
        QJsonObject o;
        o[QStringLiteral("take")] = run.take;
        o[QStringLiteral("file")] = run.file;
        o[QStringLiteral("method")] = run.method;
        o[QStringLiteral("frames")] = run.frames;
        o[QStringLiteral("frameTime")] = run.frameTime;
        o[QStringLiteral("analysisMs")] = tidy(run.analysisMs);
        QJsonArray cands;
        for (int f : run.candidates)
            cands.append(f);
        o[QStringLiteral("candidates")] = cands;
        QJsonArray scores;
        for (size_t t = 0; t < opt.tolerances.size(); ++t) {
            const MatchResult &r = run.results[t];
            scores.append(countsJson(opt.tolerances[t], r.counts, r.editsFromCandidates(opt.dragTolerance), r.editsFromEmpty()));
        }
        o[QStringLiteral("scores")] = scores;
        takes.append(o);
    }
    QJsonArray total;
    for (const Detector *d : opt.detectors) {
        const auto it = pooled.find(d->id());
        if (it == pooled.end())
            continue;
        const Pooled &p = it->second;
        QJsonObject o;
        o[QStringLiteral("method")] = d->id();
        o[QStringLiteral("takes")] = p.takes;
        o[QStringLiteral("frames")] = static_cast<double>(p.totalFrames);
        o[QStringLiteral("msPerClip")] = tidy(p.takes > 0 ? p.totalMs / p.takes : 0.0);
        o[QStringLiteral("msPer10kFrames")] = tidy(p.totalFrames > 0 ? p.totalMs * 10000.0 / p.totalFrames : 0.0);
        QJsonArray scores;
        for (size_t t = 0; t < opt.tolerances.size(); ++t)
            scores.append(countsJson(opt.tolerances[t], p.counts[t], p.fromCandidates[t], p.fromEmpty[t]));
        o[QStringLiteral("scores")] = scores;
        total.append(o);
    }
    QJsonObject params;
    params[QStringLiteral("param")] = opt.params.param;
    params[QStringLiteral("cutoffHz")] = opt.params.cutoffHz;
    params[QStringLiteral("minGapSeconds")] = opt.params.minGapSeconds;
    params[QStringLiteral("dragToleranceSeconds")] = opt.dragTolerance;
    return QJsonObject{{QStringLiteral("params"), params},
                       {QStringLiteral("takes"), takes},
                       {QStringLiteral("missing"), QJsonArray::fromStringList(missing)},
                       {QStringLiteral("pooled"), total}};
}

/** Row colours of the chart (Okabe-Ito: distinguishable with colour-vision deficiencies). */
QColor rowColor(size_t i)
{
    static const QColor colors[] = {QColor(0xE6, 0x9F, 0x00), QColor(0x56, 0xB4, 0xE9), QColor(0x00, 0x9E, 0x73),
                                    QColor(0xCC, 0x79, 0xA7), QColor(0xD5, 0x5E, 0x00), QColor(0x00, 0x72, 0xB2)};
    return colors[i % (sizeof colors / sizeof colors[0])];
}

bool writePlot(const std::vector<TakeRun> &runs, const GroundTruth &gt, const Options &opt)
{
    std::vector<PlotRow> rows;
    const std::vector<float> *signal = nullptr;
    double frameTime = 0;
    // The headline tolerance (0.5 s) when it was evaluated, else the first one.
    size_t t = 0;
    for (size_t i = 0; i < opt.tolerances.size(); ++i)
        if (opt.tolerances[i] == 0.5)
            t = i;
    for (const TakeRun &run : runs) {
        if (run.take != gt.take)
            continue;
        if (!signal || run.method == QLatin1String(SwingDetector::kId)) {
            signal = &run.filtered;
            frameTime = run.frameTime;
        }
        PlotRow row;
        row.label = run.method;
        const MatchCounts &c = run.results[t].counts;
        row.stats = QStringLiteral("P %1 R %2 F1 %3").arg(c.precision(), 0, 'f', 2).arg(c.recall(), 0, 'f', 2).arg(c.f1(), 0, 'f', 2);
        row.frames = run.candidates;
        for (int f : run.candidates) {
            const auto &m = run.results[t].matches;
            row.matched.push_back(std::any_of(m.begin(), m.end(), [f](const CutMatch &x) { return x.detected == f; }));
        }
        row.color = rowColor(rows.size());
        rows.push_back(row);
    }
    if (!signal)
        return false;
    const QString title = QCoreApplication::translate("Cli", "%1: true cuts and candidates (tolerance ±%2 s)")
                              .arg(gt.take).arg(opt.tolerances[t]);
    const QImage image = renderEvaluationPlot(title, *signal, frameTime, gt.cuts, opt.tolerances[t], rows);
    if (!image.save(opt.plotPath)) {
        writeErr(QCoreApplication::translate("Cli", "%1: cannot write the chart (use .png or .jpg)\n").arg(opt.plotPath));
        return false;
    }
    return true;
}

class EvaluateCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("evaluate"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Score detectors against ground-truth cuts: precision, recall, F1, offsets, edits, timing.");
    }
    QString synopsis() const override { return QStringLiteral("--gt GT.json TAKE | --gt-dir DIR --take-dir DIR"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("TAKE"), QCoreApplication::translate("Cli", "The take (.bvh or .amc) that GT.json annotates."),
                                     QStringLiteral("[TAKE]"));
        parser.addOption(QCommandLineOption(QStringLiteral("gt"), QCoreApplication::translate("Cli", "Ground-truth JSON of TAKE (format of score_cuts.py)."),
                                            QStringLiteral("GT.json")));
        parser.addOption(QCommandLineOption(QStringLiteral("gt-dir"),
                                            QCoreApplication::translate("Cli", "Folder of ground-truth JSON files; each names its take (\"take\", or the file name)."),
                                            QStringLiteral("DIR")));
        parser.addOption(QCommandLineOption(QStringLiteral("take-dir"),
                                            QCoreApplication::translate("Cli", "Folder with the takes <take>.bvh (or .amc) for --gt-dir."),
                                            QStringLiteral("DIR")));
        addDetectionOptions(parser, MethodChoice::OneOrAllOrLibrary);
        parser.addOption(QCommandLineOption(QStringLiteral("tol"),
                                            QCoreApplication::translate("Cli", "Evaluate only at this tolerance in seconds (default: 0.25, 0.5 and 1.0)."),
                                            QStringLiteral("S")));
        parser.addOption(QCommandLineOption(QStringLiteral("drag-tol"),
                                            QCoreApplication::translate("Cli", "A matched cut closer than this to its true cut needs no drag (default %1 s).")
                                                .arg(kDefaultDragToleranceSeconds),
                                            QStringLiteral("S"), QString::number(kDefaultDragToleranceSeconds)));
        parser.addOption(QCommandLineOption(QStringLiteral("json"), QCoreApplication::translate("Cli", "Print JSON instead of tables.")));
        parser.addOption(QCommandLineOption(QStringLiteral("plot"),
                                            QCoreApplication::translate("Cli", "Write a chart of the (first) take: signal, true cuts, each detector's candidates (.png)."),
                                            QStringLiteral("FILE")));
        parser.addOption(QCommandLineOption(QStringLiteral("cross-validate"),
                                            QCoreApplication::translate("Cli", "Leave-one-take-out: for each take, choose the sensitivity on the other takes and score it on this one (at --tol, default 0.5 s).")));
        parser.addOption(QCommandLineOption(QStringLiteral("settings-grid"),
                                            QCoreApplication::translate("Cli", "With --cross-validate: also choose the change-point detector's internal settings (512 combinations around the defaults).")));
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        Options opt;
        if (const int code = readOptions(parser, opt))
            return code;
        std::vector<Job> jobs;
        QStringList missing;
        int exitCode = ExitOk;
        const bool folderMode = parser.isSet(QStringLiteral("gt-dir"));
        if (folderMode) {
            if (!parser.isSet(QStringLiteral("take-dir")) || parser.isSet(QStringLiteral("gt")) || !context.files.isEmpty())
                return usageError(QCoreApplication::translate("Cli", "--gt-dir needs --take-dir and no --gt or TAKE"));
            const QDir gtDir(parser.value(QStringLiteral("gt-dir"))), takeDir(parser.value(QStringLiteral("take-dir")));
            if (!gtDir.exists())
                return usageError(QCoreApplication::translate("Cli", "no such folder: %1").arg(gtDir.path()));
            for (const QString &name : gtDir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
                QString error;
                auto gt = GroundTruth::readFile(gtDir.filePath(name), &error);
                if (!gt) {
                    writeErr(error + QLatin1Char('\n'));
                    exitCode = ExitBadInput;
                    continue;
                }
                Job job{*gt, QString()};
                for (const QString &stem : {gt->take, QFileInfo(name).completeBaseName()})
                    for (const char *ext : {".bvh", ".amc"})
                        if (job.takePath.isEmpty() && QFileInfo::exists(takeDir.filePath(stem + QLatin1String(ext))))
                            job.takePath = takeDir.filePath(stem + QLatin1String(ext));
                jobs.push_back(job);
            }
        } else {
            if (!parser.isSet(QStringLiteral("gt")) || context.files.size() != 1)
                return usageError(QCoreApplication::translate("Cli", "evaluate needs --gt GT.json and one TAKE, or --gt-dir and --take-dir"));
            QString error;
            auto gt = GroundTruth::readFile(parser.value(QStringLiteral("gt")), &error);
            if (!gt) {
                writeErr(error + QLatin1Char('\n'));
                return ExitBadInput;
            }
            jobs.push_back(Job{*gt, context.files.first()});
        }

        if (opt.crossValidate)
            return crossValidate(jobs, opt, exitCode);

        std::vector<TakeRun> runs;
        std::map<QString, Pooled> pooled;
        for (const Detector *d : opt.detectors) {
            Pooled &p = pooled[d->id()];
            p.counts.resize(opt.tolerances.size());
            p.fromCandidates.resize(opt.tolerances.size());
            p.fromEmpty.resize(opt.tolerances.size());
        }
        for (const Job &job : jobs) {
            const size_t before = runs.size();
            const bool ok = !job.takePath.isEmpty() && evaluateTake(job, opt, runs);
            if (!ok) {
                // As score_cuts.py does for a missing detection file: the cuts count, nothing was found.
                missing << job.truth.take;
                if (job.takePath.isEmpty())
                    writeErr(QCoreApplication::translate("Cli", "%1: no take %1.bvh or .amc in the take folder\n").arg(job.truth.take));
                exitCode = ExitBadInput;
                for (auto &[id, p] : pooled)
                    for (MatchCounts &c : p.counts)
                        c.truth += static_cast<int>(job.truth.cuts.size());
                continue;
            }
            for (size_t i = before; i < runs.size(); ++i) {
                const TakeRun &run = runs[i];
                Pooled &p = pooled[run.method];
                ++p.takes;
                p.totalMs += run.analysisMs;
                p.totalFrames += run.frames;
                for (size_t t = 0; t < opt.tolerances.size(); ++t) {
                    p.counts[t] += run.results[t].counts;
                    p.fromCandidates[t] += run.results[t].editsFromCandidates(opt.dragTolerance);
                    p.fromEmpty[t] += run.results[t].editsFromEmpty();
                }
            }
        }
        if (opt.json)
            writeOut(QJsonDocument(jsonReport(runs, pooled, opt, missing)).toJson(QJsonDocument::Indented));
        else
            writeOut(textReport(runs, pooled, opt, missing));
        if (!opt.plotPath.isEmpty()) {
            const auto first = std::find_if(jobs.begin(), jobs.end(), [&](const Job &j) { return !missing.contains(j.truth.take); });
            if (first == jobs.end() || !writePlot(runs, first->truth, opt))
                exitCode = ExitBadInput;
        }
        return exitCode;
    }

private:
    /**
     * Reads every annotated take once. A ground-truth file or take that cannot be read stops it:
     * folds over a silently smaller set of takes would not compare with other runs.
     */
    static int crossValidate(const std::vector<Job> &jobs, const Options &opt, int exitCode)
    {
        if (exitCode != ExitOk)
            return exitCode; // the unreadable ground-truth file was reported while reading the folder
        if (opt.library)
            return crossValidateLibrary(jobs, opt);
        std::vector<AnnotatedTake> takes;
        for (const Job &job : jobs) {
            if (job.takePath.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: no take %1.bvh or .amc in the take folder\n").arg(job.truth.take));
                return ExitBadInput;
            }
            AnnotatedTake take{job.truth, {}};
            Take motion;
            if (!loadTake(job.takePath, motion) || !computeTakeFeatures(job.takePath, motion, take.features))
                return ExitBadInput;
            takes.push_back(std::move(take));
        }
        CrossValidationRequest request;
        request.detectors = opt.detectors;
        request.params = opt.params;
        request.toleranceSeconds = opt.tolerances.size() == 1 ? opt.tolerances.front() : 0.5;
        request.settingsGrid = opt.settingsGrid;
        request.json = opt.json;
        return runCrossValidation(takes, request);
    }

    /** Each annotated take against a library of the others (their truth as curated cuts and labels). */
    static int crossValidateLibrary(const std::vector<Job> &jobs, const Options &opt)
    {
        std::vector<LibraryFoldTake> takes;
        for (const Job &job : jobs) {
            if (job.takePath.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: no take %1.bvh or .amc in the take folder\n").arg(job.truth.take));
                return ExitBadInput;
            }
            Take motion;
            auto features = std::make_shared<FeatureSignal>();
            if (!loadTake(job.takePath, motion) || !computeTakeFeatures(job.takePath, motion, *features))
                return ExitBadInput;
            const QString why = job.truth.segmentProblem(motion.motion.frameCount());
            if (!why.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(job.truth.take, why) + QLatin1Char('\n'));
                return ExitBadInput;
            }
            LibraryFoldTake t;
            t.truth = job.truth;
            t.directions = std::make_shared<const std::vector<float>>(computeBoneDirections(motion, features->boneMap));
            t.boneLengths = restBoneLengths(motion, features->boneMap);
            t.features = std::move(features);
            takes.push_back(std::move(t));
        }
        return runLibraryCrossValidation(takes, opt.dragTolerance, opt.json);
    }

    static int readOptions(const QCommandLineParser &parser, Options &opt)
    {
        if (const int code = detectionParamsFromOptions(parser, opt.params, MethodChoice::OneOrAllOrLibrary))
            return code;
        if (opt.params.method == QLatin1String(kLibraryMethodId)) {
            if (!parser.isSet(QStringLiteral("cross-validate")))
                return usageError(QCoreApplication::translate("Cli", "--method library is evaluated with --cross-validate (each take against a library of the others)"));
            opt.library = true;
            opt.crossValidate = true;
        } else if (opt.params.method.isEmpty()) {
            opt.detectors = Detector::all();
            opt.params.method = DetectionParams().method;  // each detector sets its own id when it runs
        } else
            opt.detectors = {Detector::find(opt.params.method)};
        bool ok = false;
        if (parser.isSet(QStringLiteral("tol"))) {
            const double tol = parser.value(QStringLiteral("tol")).toDouble(&ok);
            if (!ok || !(tol >= 0.0 && tol < 1e6))
                return usageError(QCoreApplication::translate("Cli", "--tol must be a number of seconds, not '%1'").arg(parser.value(QStringLiteral("tol"))));
            opt.tolerances = {tol};
        } else {
            opt.tolerances.assign(kEvaluationTolerances.begin(), kEvaluationTolerances.end());
        }
        opt.dragTolerance = parser.value(QStringLiteral("drag-tol")).toDouble(&ok);
        if (!ok || !(opt.dragTolerance >= 0.0))
            return usageError(QCoreApplication::translate("Cli", "--drag-tol must be a number of seconds, not '%1'").arg(parser.value(QStringLiteral("drag-tol"))));
        opt.json = parser.isSet(QStringLiteral("json"));
        opt.plotPath = parser.value(QStringLiteral("plot"));
        opt.crossValidate = parser.isSet(QStringLiteral("cross-validate"));
        opt.settingsGrid = parser.isSet(QStringLiteral("settings-grid"));
        if (opt.settingsGrid && !opt.crossValidate)
            return usageError(QCoreApplication::translate("Cli", "--settings-grid needs --cross-validate"));
        if (opt.crossValidate && !opt.plotPath.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "--plot cannot be combined with --cross-validate"));
        return ExitOk;
    }
};

const CliRegistration<EvaluateCommand> registration;

} // namespace
} // namespace mocapcut::cli
