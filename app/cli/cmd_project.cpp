// mocapcut-cli project new|add|detect|show: segment a library of takes from scripts.
#include "clicommand.h"
#include "clitake.h"

#include "analysis/bonedirections.h"
#include "analysis/detector.h"
#include "analysis/detectorsupport.h"
#include "analysis/evaluation.h"
#include "document/curatedlibrary.h"
#include "document/project.h"
#include "document/projectio.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace mocapcut::cli {
namespace {

QString stateId(SourceState s)
{
    switch (s) {
    case SourceState::Ok: return QStringLiteral("ok");
    case SourceState::Missing: return QStringLiteral("missing");
    case SourceState::Changed: return QStringLiteral("changed");
    }
    return {};
}

/** Opens P into project; prints the error and returns false when it cannot be read. */
bool openProject(const QString &path, Project &project)
{
    LoadedProject loaded;
    LoadError error;
    if (!loadProject(path, loaded, error)) {
        writeErr(error.toString() + QLatin1Char('\n'));
        return false;
    }
    for (const QString &w : std::as_const(loaded.warnings))
        writeErr(QCoreApplication::translate("Cli", "warning: %1").arg(w) + QLatin1Char('\n'));
    applyLoadedProject(project, std::move(loaded));
    return true;
}

bool save(Project &project, const QString &path)
{
    QString why;
    if (!saveProject(project, path, &why)) {
        writeErr(why + QLatin1Char('\n'));
        return false;
    }
    return true;
}

/** Takes selected by --take (name, file name or 1-based index); all when not given. */
bool selectTakes(const QCommandLineParser &parser, const Project &project, QList<MotionDocument *> &out)
{
    if (!parser.isSet(QStringLiteral("take"))) {
        out = project.takes();
        return true;
    }
    const QString want = parser.value(QStringLiteral("take"));
    bool isIndex = false;
    const int index = want.toInt(&isIndex);
    for (int i = 0; i < project.takeCount(); ++i) {
        MotionDocument *d = project.take(i);
        if ((isIndex && index == i + 1) || d->name() == want || QFileInfo(d->source().absolutePath).fileName() == want
            || d->source().absolutePath == QFileInfo(want).absoluteFilePath())
            out << d;
    }
    if (out.isEmpty()) {
        usageError(QCoreApplication::translate("Cli", "the project has no take '%1'").arg(want));
        return false;
    }
    return true;
}

QJsonObject projectSummary(const Project &project, int formatVersion)
{
    QJsonArray takes;
    for (const MotionDocument *d : project.takes()) {
        QJsonObject t;
        t[QStringLiteral("name")] = d->name();
        QJsonObject src;
        src[QStringLiteral("path")] = d->source().absolutePath;
        src[QStringLiteral("state")] = stateId(d->sourceState());
        if (!d->source().stateMessage.isEmpty())
            src[QStringLiteral("message")] = d->source().stateMessage;
        src[QStringLiteral("sha256")] = QString::fromLatin1(d->source().sha256);
        t[QStringLiteral("source")] = src;
        t[QStringLiteral("frames")] = d->frameCount();
        t[QStringLiteral("frameTime")] = d->frameTime();
        QJsonObject det;
        det[QStringLiteral("method")] = d->detectionParams().method;
        det[QStringLiteral("param")] = d->detectionParams().param;
        det[QStringLiteral("cutoffHz")] = d->detectionParams().cutoffHz;
        det[QStringLiteral("minGapSeconds")] = d->detectionParams().minGapSeconds;
        t[QStringLiteral("detection")] = det;
        QJsonArray cuts;
        int confirmed = 0;
        for (const Cut &c : d->cutList().cuts()) {
            QJsonObject o;
            o[QStringLiteral("frame")] = c.frame;
            o[QStringLiteral("state")] = c.isConfirmed() ? QStringLiteral("confirmed") : QStringLiteral("candidate");
            confirmed += c.isConfirmed() ? 1 : 0;
            cuts.append(o);
        }
        t[QStringLiteral("cuts")] = cuts;
        t[QStringLiteral("confirmedCuts")] = confirmed;
        QJsonArray clips;
        for (const Clip &c : d->cutList().clips()) {
            QJsonObject o;
            o[QStringLiteral("index")] = c.index + 1;
            o[QStringLiteral("start")] = c.first;
            o[QStringLiteral("end")] = c.last;
            o[QStringLiteral("frames")] = c.frameCount();
            o[QStringLiteral("seconds")] = tidy(c.frameCount() * d->frameTime());
            o[QStringLiteral("label")] = c.label;
            o[QStringLiteral("excluded")] = c.excluded;
            clips.append(o);
        }
        t[QStringLiteral("clips")] = clips;
        takes.append(t);
    }
    QJsonObject out;
    out[QStringLiteral("path")] = project.path();
    out[QStringLiteral("formatVersion")] = formatVersion;
    out[QStringLiteral("labels")] = QJsonArray::fromStringList(project.labelVocabulary());
    out[QStringLiteral("takes")] = takes;
    return out;
}

class ProjectCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("project"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Create and segment a project (library of takes): new, add, detect, show, import-truth.");
    }
    QString synopsis() const override { return QStringLiteral("new|add|detect|show|import-truth PROJECT [TAKE...]"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("ACTION"),
                                     QCoreApplication::translate("Cli",
                                                                 "new PROJECT: create an empty project file.\n"
                                                                 "add PROJECT TAKE...: add takes (detecting candidates unless --no-detect).\n"
                                                                 "detect PROJECT: replace candidates with a new detection run, keeping confirmed cuts.\n"
                                                                 "show PROJECT: print a JSON summary of takes, cuts and clips.\n"
                                                                 "import-truth PROJECT --gt-dir DIR: confirmed cuts and clip labels from ground truth, as if curated by hand."),
                                     QStringLiteral("new|add|detect|show|import-truth"));
        parser.addPositionalArgument(QStringLiteral("PROJECT"), QCoreApplication::translate("Cli", "The project file (.mocapcut)."));
        addDetectionOptions(parser, MethodChoice::OneOrLibrary);
        parser.addOption(QCommandLineOption(QStringLiteral("gt-dir"),
                                            QCoreApplication::translate("Cli", "import-truth: directory of ground-truth JSON files named after the takes."),
                                            QStringLiteral("DIR")));
        parser.addOption(QCommandLineOption(QStringLiteral("take"),
                                            QCoreApplication::translate("Cli", "detect: only this take (name, file name or 1-based index)."),
                                            QStringLiteral("T")));
        parser.addOption(QCommandLineOption(QStringLiteral("no-detect"), QCoreApplication::translate("Cli", "add: do not detect candidates.")));
        parser.addOption(QCommandLineOption(QStringLiteral("force"), QCoreApplication::translate("Cli", "new: replace an existing file.")));
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.size() < 2)
            return usageError(QCoreApplication::translate("Cli", "project needs an action (new, add, detect, show, import-truth) and a PROJECT file"));
        const QString action = context.files[0];
        const QString path = QFileInfo(context.files[1]).absoluteFilePath();
        const QStringList rest = context.files.mid(2);
        if (action == QLatin1String("new"))
            return create(parser, path, rest);
        if (action == QLatin1String("add"))
            return add(parser, path, rest);
        if (action == QLatin1String("detect"))
            return detect(parser, path, rest);
        if (action == QLatin1String("show"))
            return show(path, rest);
        if (action == QLatin1String("import-truth"))
            return importTruth(parser, path, rest);
        return usageError(QCoreApplication::translate("Cli", "unknown project action '%1'; use new, add, detect, show or import-truth").arg(action));
    }

private:
    static int create(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project new takes no TAKE arguments; use project add"));
        if (QFileInfo::exists(path) && !parser.isSet(QStringLiteral("force"))) {
            writeErr(QCoreApplication::translate("Cli", "%1: the file exists; use --force to replace it").arg(path) + QLatin1Char('\n'));
            return ExitBadInput;
        }
        Project project;
        return save(project, path) ? int(ExitOk) : int(ExitBadInput);
    }

    static int add(const QCommandLineParser &parser, const QString &path, const QStringList &takes)
    {
        if (takes.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project add needs at least one TAKE"));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params))
            return code;
        Project project;
        if (!openProject(path, project))
            return ExitBadInput;
        int code = ExitOk;
        for (const QString &t : takes) {
            const QString abs = QFileInfo(t).absoluteFilePath();
            // One take per animation of the file; the ones already in the project are skipped.
            bool skipped = false;
            const auto wanted = [&](int animation) {
                const bool isNew = project.indexOfSource(abs, animation) < 0;
                skipped = skipped || !isNew;
                return isNew;
            };
            std::vector<TakeData> added;
            LoadError error;
            if (!loadNewTakes(abs, added, error, !parser.isSet(QStringLiteral("no-detect")), {}, params, std::nullopt, wanted)) {
                writeErr(error.toString() + QLatin1Char('\n'));
                code = ExitBadInput;
                continue;
            }
            if (skipped)
                writeErr(QCoreApplication::translate("Cli", "%1: already in the project, skipped").arg(t) + QLatin1Char('\n'));
            for (TakeData &data : added) {
                if (!data.features)
                    writeErr(QCoreApplication::translate("Cli", "warning: %1: %2").arg(data.name, data.featureMessage) + QLatin1Char('\n'));
                writeOut(QCoreApplication::translate("Cli", "%1: %2 frames, %n cut(s)", nullptr, data.cuts.cutCount())
                             .arg(data.name).arg(data.cuts.frameCount())
                         + QLatin1Char('\n'));
                project.addTake(std::move(data));
            }
        }
        if (project.isModified() && !save(project, path))
            return ExitBadInput;
        return code;
    }

    static int detect(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project detect takes no TAKE arguments; use --take"));
        DetectionParams options;
        if (const int code = detectionParamsFromOptions(parser, options, MethodChoice::OneOrLibrary))
            return code;
        Project project;
        if (!openProject(path, project))
            return ExitBadInput;
        QList<MotionDocument *> docs;
        if (!selectTakes(parser, project, docs))
            return ExitUsage;
        if (options.method == QLatin1String(kLibraryMethod)) {
            const int code = detectWithLibrary(project, docs);
            if (project.isModified() && !save(project, path))
                return ExitBadInput;
            return code;
        }
        int code = ExitOk;
        for (MotionDocument *d : std::as_const(docs)) {
            // Options given on the command line override the take's own parameters.
            DetectionParams p = d->detectionParams();
            if (parser.isSet(QStringLiteral("method")))
                p.method = options.method;
            if (parser.isSet(QStringLiteral("param")))
                p.param = options.param;
            if (parser.isSet(QStringLiteral("cutoff")))
                p.cutoffHz = options.cutoffHz;
            if (parser.isSet(QStringLiteral("min-gap")))
                p.minGapSeconds = options.minGapSeconds;
            const EditResult r = d->setDetectionParams(p, true);
            if (!r.ok()) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), r.reason) + QLatin1Char('\n'));
                code = ExitBadInput;
                continue;
            }
            int candidates = 0;
            for (const Cut &c : d->cutList().cuts())
                candidates += c.isConfirmed() ? 0 : 1;
            writeOut(QCoreApplication::translate("Cli", "%1: %n candidate(s), %2 confirmed cut(s) kept", nullptr, candidates)
                         .arg(d->name()).arg(d->cutCount() - candidates)
                     + QLatin1Char('\n'));
        }
        if (project.isModified() && !save(project, path))
            return ExitBadInput;
        return code;
    }

    /**
     * Proposals of the project's curated takes for the selected takes without confirmed cuts:
     * the candidates replaced, the suggested labels set on clips that have none. Without a
     * curated take: a message and the change-point detector.
     */
    static int detectWithLibrary(Project &project, const QList<MotionDocument *> &docs)
    {
        const LabelLibrary library = LabelLibrary::build(curatedTakesOf(project));
        if (library.isEmpty())
            writeErr(QCoreApplication::translate("Cli", "the project has no curated take (confirmed cuts and labelled clips) to learn from; "
                                                        "using the change-point detector")
                     + QLatin1Char('\n'));
        int code = ExitOk;
        for (MotionDocument *d : docs) {
            bool confirmed = false;
            for (const Cut &c : d->cutList().cuts())
                confirmed = confirmed || c.isConfirmed();
            if (confirmed)
                continue;
            if (!d->features()) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), d->featureMessage()) + QLatin1Char('\n'));
                code = ExitBadInput;
                continue;
            }
            if (library.isEmpty()) {
                DetectionParams p = d->detectionParams();
                p.method = QStringLiteral("changepoint");
                d->setDetectionParams(p, true);
            } else {
                const LibraryProposal proposal = library.propose(*d->features(), computeBoneDirections(d->take(), d->features()->boneMap));
                auto output = std::make_shared<DetectionOutput>(detectorsupport::chartOutput(*d->features(), d->detectionParams().cutoffHz));
                output->candidates = libraryCandidates(proposal);
                const EditResult r = d->applyDetection(output);
                if (!r.ok()) {
                    writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), r.reason) + QLatin1Char('\n'));
                    code = ExitBadInput;
                    continue;
                }
                for (int i = 0; i < static_cast<int>(proposal.clips.size()) && i < d->cutList().clipCount(); ++i)
                    if (!proposal.clips[static_cast<size_t>(i)].label.isEmpty() && d->cutList().clipAttributes(i).label.isEmpty())
                        d->setClipLabel(i, proposal.clips[static_cast<size_t>(i)].label);
            }
            int labelled = 0;
            for (const ClipAttributes &a : d->cutList().allClipAttributes())
                labelled += a.label.isEmpty() ? 0 : 1;
            writeOut(QCoreApplication::translate("Cli", "%1: %n candidate(s), %2 labelled clip(s)", nullptr, d->cutCount())
                         .arg(d->name()).arg(labelled)
                     + QLatin1Char('\n'));
        }
        return code;
    }

    /**
     * For every take with DIR/<take>.json: confirmed cuts at the true cuts and the clip labels
     * from the segments. A file that does not fit its take stops the import (nothing saved).
     */
    static int importTruth(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project import-truth takes no TAKE arguments"));
        if (!parser.isSet(QStringLiteral("gt-dir")))
            return usageError(QCoreApplication::translate("Cli", "project import-truth needs --gt-dir DIR"));
        const QDir dir(parser.value(QStringLiteral("gt-dir")));
        if (!dir.exists()) {
            writeErr(QCoreApplication::translate("Cli", "%1: no such directory").arg(dir.path()) + QLatin1Char('\n'));
            return ExitBadInput;
        }
        Project project;
        if (!openProject(path, project))
            return ExitBadInput;
        std::vector<std::pair<MotionDocument *, CutList>> imports;
        for (MotionDocument *d : project.takes()) {
            const QString base = d->source().absolutePath.isEmpty() ? d->name() : QFileInfo(d->source().absolutePath).completeBaseName();
            const QString file = dir.filePath(base + QStringLiteral(".json"));
            if (!QFileInfo::exists(file))
                continue;
            QString error;
            const std::optional<GroundTruth> gt = GroundTruth::readFile(file, &error);
            if (!gt) {
                writeErr(error + QLatin1Char('\n'));
                return ExitBadInput;
            }
            CutList cuts;
            const QString why = curatedCutsFromTruth(*gt, d->frameCount(), cuts);
            if (!why.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: does not fit take %2: %3").arg(file, d->name(), why) + QLatin1Char('\n'));
                return ExitBadInput;
            }
            imports.emplace_back(d, std::move(cuts));
        }
        for (auto &[d, cuts] : imports) {
            if (d->cutCount() > 0)
                d->removeCutsInRange(0, d->frameCount());
            for (const Cut &c : cuts.cuts()) {
                const EditResult r = d->insertCut(c.frame);
                if (!r.ok()) {
                    writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), r.reason) + QLatin1Char('\n'));
                    return ExitBadInput;
                }
            }
            for (int i = 0; i < cuts.clipCount(); ++i)
                if (d->cutList().clipAttributes(i).label != cuts.clipAttributes(i).label)
                    d->setClipLabel(i, cuts.clipAttributes(i).label);
            writeOut(QCoreApplication::translate("Cli", "%1: %n confirmed cut(s) and their clip labels from the ground truth", nullptr, cuts.cutCount())
                         .arg(d->name())
                     + QLatin1Char('\n'));
        }
        if (imports.empty())
            writeErr(QCoreApplication::translate("Cli", "warning: no ground truth in %1 matches a take of the project").arg(dir.path()) + QLatin1Char('\n'));
        if (project.isModified() && !save(project, path))
            return ExitBadInput;
        return ExitOk;
    }

    static int show(const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project show takes no TAKE arguments"));
        Project project;
        if (!openProject(path, project))
            return ExitBadInput;
        writeOut(QJsonDocument(projectSummary(project, ProjectReader::peekVersion(path))).toJson(QJsonDocument::Indented));
        return ExitOk;
    }
};

const CliRegistration<ProjectCommand> registration;

} // namespace
} // namespace mocapcut::cli
