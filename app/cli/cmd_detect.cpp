// mocapcut-cli detect FILE...: cut candidates of one or more takes.
#include "clicommand.h"
#include "clitake.h"

#include "analysis/detector.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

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

struct Result {
    QString file;
    int frames = 0;
    double frameTime = 0;
    DetectionParams params;
    CandidateList candidates;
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
        o[QStringLiteral("swingLeft")] = tidy(c.swingLeft);
        o[QStringLiteral("swingRight")] = tidy(c.swingRight);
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
    out[QStringLiteral("timing")] = timing;
    return out;
}

QString toTable(const Result &r)
{
    QString text = QCoreApplication::translate("Cli", "%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidate(s)", nullptr,
                                               static_cast<int>(r.candidates.size()))
                       .arg(QFileInfo(r.file).fileName())
                       .arg(r.frames)
                       .arg(r.frameTime > 0 ? 1.0 / r.frameTime : 0.0, 0, 'g', 4)
                       .arg(r.params.method)
                       .arg(r.params.param)
                       .arg(r.params.cutoffHz)
                 + QLatin1Char('\n');
    text += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                .arg(QCoreApplication::translate("Cli", "frame"), 7)
                .arg(QCoreApplication::translate("Cli", "time s"), 8)
                .arg(QCoreApplication::translate("Cli", "kind"), 5)
                .arg(QCoreApplication::translate("Cli", "swing L"), 8)
                .arg(QCoreApplication::translate("Cli", "swing R"), 8)
                .arg(QCoreApplication::translate("Cli", "ratio"), 6);
    for (const Candidate &c : r.candidates)
        text += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                    .arg(c.frame, 7)
                    .arg(c.frame * r.frameTime, 8, 'f', 3)
                    .arg(kindId(c.kind), 5)
                    .arg(c.swingLeft, 8, 'f', 3)
                    .arg(c.swingRight, 8, 'f', 3)
                    .arg(c.ratio, 6, 'f', 3);
    text += QCoreApplication::translate("Cli", "load %1 ms, analysis %2 ms").arg(r.loadMs, 0, 'f', 1).arg(r.analysisMs, 0, 'f', 1)
            + QLatin1Char('\n');
    return text;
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
                                     QCoreApplication::translate("Cli", "One or more .bvh or .amc takes. A file that cannot be read is reported on stderr and skipped (exit code 2)."),
                                     QStringLiteral("FILE..."));
        addDetectionOptions(parser);
        parser.addOption(QCommandLineOption(QStringLiteral("json"),
                                            QCoreApplication::translate("Cli", "Print JSON: one indented object for one file, one object per line for several.")));
        parser.addOption(QCommandLineOption(QStringLiteral("jsonl"),
                                            QCoreApplication::translate("Cli", "Print JSON Lines: one compact object per file and line.")));
    }
    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "detect needs at least one FILE"));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params))
            return code;
        const Detector *detector = Detector::find(params.method);
        const bool jsonLines = parser.isSet(QStringLiteral("jsonl")) || (parser.isSet(QStringLiteral("json")) && context.files.size() > 1);
        const bool json = jsonLines || parser.isSet(QStringLiteral("json"));

        int exitCode = ExitOk;
        bool firstTable = true;
        for (const QString &path : context.files) {
            Result r;
            r.file = path;
            r.params = params;
            QElapsedTimer timer;
            timer.start();
            Take take;
            if (!loadTake(path, take)) {
                exitCode = ExitBadInput;
                continue;
            }
            r.loadMs = timer.nsecsElapsed() / 1e6;
            timer.restart();
            FeatureSignal features;
            if (!computeTakeFeatures(path, take, features)) {
                exitCode = ExitBadInput;
                continue;
            }
            const DetectionOutput output = detector->detect(features, params);
            r.analysisMs = timer.nsecsElapsed() / 1e6;
            r.frames = take.motion.frameCount();
            r.frameTime = take.motion.frameTime();
            r.candidates = output.candidates;
            if (json) {
                writeOut(QJsonDocument(toJson(r)).toJson(jsonLines ? QJsonDocument::Compact : QJsonDocument::Indented));
                if (jsonLines)
                    writeOut(QByteArrayLiteral("\n"));
            } else {
                if (!firstTable)
                    writeOut(QByteArrayLiteral("\n"));
                writeOut(toTable(r));
                firstTable = false;
            }
            std::fflush(stdout);
        }
        return exitCode;
    }
};

const CliRegistration<DetectCommand> registration;

} // namespace
} // namespace mocapcut::cli
