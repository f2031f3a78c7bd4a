// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli export PROJECT_OR_TAKE --out DIR: every clip as its own BVH (or glTF, FBX) plus a manifest.
#include "clicache.h"
#include "clicommand.h"
#include "cliproject.h"
#include "clitake.h"

#include "document/clippicker.h"
#include "project/libraryclips.h"
#include "document/project.h"
#include "project/projectexport.h"
#include "project/projectio.h"
#include "io/clipexporter.h"
#include "io/exportformats.h"
#include "io/takeformat.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>

namespace mocapcut::cli {
namespace {

bool parseFrames(const QString &text, std::vector<int> &out)
{
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int f = part.trimmed().toInt(&ok);
        if (!ok)
            return false;
        out.push_back(f);
    }
    return !out.empty();
}

class ExportCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("export"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Export clips as separate BVH, glTF or FBX files with a JSON and CSV manifest.");
    }
    QString synopsis() const override { return QStringLiteral("PROJECT_OR_TAKE"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("PROJECT_OR_TAKE"),
                                     QCoreApplication::translate("Cli", "A project (.mocapcut): its clips as segmented. A take (%1): cut at --cuts, "
                                                                        "or at the detector's candidates.")
                                         .arg(takeSuffixList()));
        parser.addOption(QCommandLineOption(QStringLiteral("out"), QCoreApplication::translate("Cli", "Output folder (created if needed)."),
                                            QStringLiteral("DIR")));
        parser.addOption(QCommandLineOption(QStringLiteral("cuts"),
                                            QCoreApplication::translate("Cli", "Take only: cut frames, comma separated (e.g. 120,560)."),
                                            QStringLiteral("FRAMES")));
        parser.addOption(QCommandLineOption(QStringLiteral("template"),
                                            QCoreApplication::translate("Cli", "File name template: {take} {index} {index:02} {label} {start} {end} {frames} (default %1).")
                                                .arg(ExportOptions().nameTemplate),
                                            QStringLiteral("T"), ExportOptions().nameTemplate));
        parser.addOption(QCommandLineOption(QStringLiteral("frame"),
                                            QCoreApplication::translate("Cli", "Export only the clip containing these frames (comma separated); "
                                                                               "on a take without cuts it is found by detecting around the frames."),
                                            QStringLiteral("F")));
        parser.addOption(QCommandLineOption(QStringLiteral("take"),
                                            QCoreApplication::translate("Cli", "Project only: export just this take (name, file name or 1-based index)."),
                                            QStringLiteral("T")));
        parser.addOption(QCommandLineOption(QStringLiteral("label"),
                                            QCoreApplication::translate("Cli", "Project only: export just the clips with this label, from every take (or --take's); case is ignored. "
                                                                               "A clip marked \"exclude from export\" is exported too when it has the label."),
                                            QStringLiteral("L")));
        parser.addOption(QCommandLineOption(QStringLiteral("include-excluded"),
                                            QCoreApplication::translate("Cli", "Also export clips marked \"exclude from export\".")));
        parser.addOption(QCommandLineOption(QStringLiteral("overwrite"),
                                            QCoreApplication::translate("Cli", "Replace clip files that already exist in the output folder "
                                                                               "(without it, export refuses and writes nothing).")));
        parser.addOption(QCommandLineOption(QStringLiteral("format"),
                                            QCoreApplication::translate("Cli", "File format of the clips: bvh, glb (binary glTF 2.0; gltf means the same) or fbx (binary FBX 7.4). Default bvh."),
                                            QStringLiteral("FORMAT"), QStringLiteral("bvh")));
        parser.addOption(QCommandLineOption(QStringLiteral("one-file"),
                                            QCoreApplication::translate("Cli", "With --format glb or fbx: one file per take, each clip a named animation in it.")));
        parser.addOption(QCommandLineOption(QStringLiteral("seam-blend"),
                                            QCoreApplication::translate("Cli", "Clips with a loop range: ease the loop's last N frames into its first so it repeats seamlessly (default 0, off)."),
                                            QStringLiteral("N"), QStringLiteral("0")));
        parser.addOption(QCommandLineOption(QStringLiteral("json"),
                                            QCoreApplication::translate("Cli", "Print the folder's manifest as JSON instead of a table "
                                                                               "(it lists every clip exported into the folder).")));
        addDetectionOptions(parser);
        addBoneMapOption(parser);
        addAnimationOption(parser);
        addCacheOptions(parser);
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        const QString second = context.files.size() == 2 ? QFileInfo(context.files[1]).suffix().toLower() : QString();
        if (context.files.size() == 2 && !parser.isSet(QStringLiteral("out")) && !QFileInfo(context.files[1]).isFile()
            && !TakeFormat::forSuffix(second) && second != QLatin1String("mocapcut"))
            // A newcomer's guess: the output folder as the second argument.
            return usageError(QCoreApplication::translate("Cli", "export takes the output folder as an option: --out %1").arg(context.files[1]));
        if (context.files.size() != 1)
            return usageError(QCoreApplication::translate("Cli", "export needs exactly one PROJECT_OR_TAKE"));
        if (!parser.isSet(QStringLiteral("out")))
            return usageError(QCoreApplication::translate("Cli", "export needs --out DIR"));
        const QString input = context.files[0];
        const QString outDir = parser.value(QStringLiteral("out"));
        ExportOptions options;
        options.nameTemplate = parser.value(QStringLiteral("template"));
        options.includeExcluded = parser.isSet(QStringLiteral("include-excluded"));
        options.overwrite = parser.isSet(QStringLiteral("overwrite"));
        if (options.nameTemplate.trimmed().isEmpty())
            return usageError(QCoreApplication::translate("Cli", "--template must not be empty"));
        const std::optional<ExportFormat> format = exportFormatById(parser.value(QStringLiteral("format")).toLower());
        if (!format)
            return usageError(QCoreApplication::translate("Cli", "--format must be one of %1, not '%2'")
                                  .arg(exportFormatIds(), parser.value(QStringLiteral("format"))));
        options.format = *format;
        options.oneFilePerTake = parser.isSet(QStringLiteral("one-file"));
        bool okBlend = false;
        options.seamBlendFrames = parser.value(QStringLiteral("seam-blend")).toInt(&okBlend);
        if (!okBlend || options.seamBlendFrames < 0)
            return usageError(QCoreApplication::translate("Cli", "--seam-blend must be a number of frames, 0 or more, not '%1'")
                                  .arg(parser.value(QStringLiteral("seam-blend"))));
        if (options.oneFilePerTake && !exportFormatInfo(options.format).severalAnimations)
            return usageError(QCoreApplication::translate("Cli", "--one-file needs --format glb or fbx"));
        std::vector<int> cutFrames;
        if (parser.isSet(QStringLiteral("cuts")) && !parseFrames(parser.value(QStringLiteral("cuts")), cutFrames))
            return usageError(QCoreApplication::translate("Cli", "--cuts must be frame numbers separated by commas, not '%1'")
                                  .arg(parser.value(QStringLiteral("cuts"))));
        std::vector<int> pickFrames;
        if (parser.isSet(QStringLiteral("frame")) && !parseFrames(parser.value(QStringLiteral("frame")), pickFrames))
            return usageError(QCoreApplication::translate("Cli", "--frame must be frame numbers separated by commas, not '%1'")
                                  .arg(parser.value(QStringLiteral("frame"))));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params))
            return code;

        Project project;
        const int loaded = isProjectFile(input) ? loadProjectInput(parser, input, cutFrames, project)
                                                : loadTakeInput(parser, input, cutFrames, pickFrames, params, project);
        if (loaded != ExitOk)
            return loaded;
        return exportAndReport(parser, project, pickFrames, outDir, options);
    }

private:
    /** A project file: its takes (just --take's, when given) with their own cuts. */
    static int loadProjectInput(const QCommandLineParser &parser, const QString &input, const std::vector<int> &cutFrames,
                                Project &project)
    {
        if (!cutFrames.empty())
            return usageError(QCoreApplication::translate("Cli", "--cuts is for a take; a project exports its own cuts"));
        // From the feature cache, as the editor opens it: the takes' motion is read one take at a
        // time by the export (a library does not fit in memory at once).
        ProjectCacheOptions cacheOptions;
        if (cacheOptionsFromParser(parser, cacheOptions) != ExitOk)
            return ExitBadInput;
        CachedProject cache;
        if (!openCachedForCli(QFileInfo(input).absoluteFilePath(), cacheOptions, cache))
            return ExitBadInput;
        applyLoadedProject(project, std::move(cache.loaded));
        if (parser.isSet(QStringLiteral("take"))) {
            const QString want = parser.value(QStringLiteral("take"));
            for (int i = project.takeCount() - 1; i >= 0; --i)
                if (!takeMatches(*project.take(i), i, want))
                    project.removeTake(i);
            if (project.takeCount() == 0) { // as loop: the project decides, not the command line (exit 2)
                writeErr(QCoreApplication::translate("Cli", "%1: the project has no take '%2'").arg(input, want) + QLatin1Char('\n'));
                return ExitBadInput;
            }
        }
        return ExitOk;
    }

    /** A take file: cut at --cuts, or by the detector unless --frame picks a clip. */
    static int loadTakeInput(const QCommandLineParser &parser, const QString &input, const std::vector<int> &cutFrames,
                             const std::vector<int> &pickFrames, const DetectionParams &params, Project &project)
    {
        if (parser.isSet(QStringLiteral("take")))
            return usageError(QCoreApplication::translate("Cli", "--take is for a project"));
        if (parser.isSet(QStringLiteral("label")))
            return usageError(QCoreApplication::translate("Cli", "--label is for a project"));
        TakeData data;
        LoadError error;
        const bool detect = cutFrames.empty() && pickFrames.empty();
        std::optional<BoneMapNames> boneMap;
        if (const int code = boneMapFromOptions(parser, boneMap))
            return code;
        int animation = 0;
        if (const int code = animationFromOptions(parser, animation))
            return code;
        if (!loadNewTake(QFileInfo(input).absoluteFilePath(), data, error, detect, {}, params, boneMap, animation)) {
            writeErr(error.toString() + QLatin1Char('\n'));
            return ExitBadInput;
        }
        if (detect && !data.features)
            writeErr(QCoreApplication::translate("Cli", "warning: %1: %2; exporting the whole take").arg(input, data.featureMessage) + QLatin1Char('\n'));
        if (!cutFrames.empty()) {
            CutList probe(data.cuts.frameCount());
            for (int f : cutFrames) {
                const QString why = probe.canInsert(f);
                if (!why.isEmpty())
                    return usageError(QCoreApplication::translate("Cli", "--cuts: %1").arg(why));
                Cut c;
                c.frame = f;
                probe.insert(c);
            }
            data.cuts = probe;
        }
        project.addTake(std::move(data));
        return ExitOk;
    }

    /** Writes the clips (or the one --frame picks) and prints the manifest. */
    static int exportAndReport(const QCommandLineParser &parser, const Project &project, const std::vector<int> &pickFrames,
                               const QString &outDir, const ExportOptions &options)
    {
        ExportResult result;
        if (!pickFrames.empty() && parser.isSet(QStringLiteral("label")))
            return usageError(QCoreApplication::translate("Cli", "--frame and --label each choose the clips: give one of them"));
        if (!pickFrames.empty()) {
            if (project.takeCount() != 1)
                return usageError(QCoreApplication::translate("Cli", "--frame needs a single take; use --take"));
            const MotionDocument *doc = project.take(0);
            const ClipPick pick = ClipPicker::pick(*doc, QList<int>(pickFrames.begin(), pickFrames.end()));
            if (!pick.ok())
                return usageError(QCoreApplication::translate("Cli", "--frame: %1").arg(pick.reason));
            if (doc->sourceState() == SourceState::Missing) {
                writeErr(missingSourceError(*doc) + QLatin1Char('\n'));
                return ExitBadInput;
            }
            result = ClipExporter::exportRange(doc->take(), doc->name(), pick.first, pick.last, pick.label, outDir, options);
        } else if (parser.isSet(QStringLiteral("label"))) {
            const QString label = parser.value(QStringLiteral("label")).trimmed();
            const std::vector<LibraryClip> clips = findLibraryClips(project, label);
            if (label.isEmpty() || clips.empty())
                return usageError(QCoreApplication::translate("Cli", "the project has no clip labelled '%1'").arg(label));
            result = exportLibraryClips(project, clips, outDir, options);
        } else {
            result = exportProject(project, outDir, options);
        }
        if (!result.conflicts.isEmpty()) {
            writeErr(QCoreApplication::translate("Cli", "%1 Nothing was written; pass --overwrite to replace them.").arg(result.error)
                     + QLatin1Char('\n'));
            return ExitUsage;
        }
        if (!result.ok()) {
            writeErr(result.error + QLatin1Char('\n'));
            return ExitBadInput;
        }
        if (parser.isSet(QStringLiteral("json"))) {
            QFile f(result.manifestJson);
            if (f.open(QIODevice::ReadOnly))
                writeOut(f.readAll());
        } else {
            for (const ExportedClip &c : std::as_const(result.clips))
                writeOut(QStringLiteral("%1  %2  %3-%4  %5\n").arg(c.take).arg(c.clipIndex, 3).arg(c.start, 7).arg(c.end, -7).arg(c.file));
            writeOut(QCoreApplication::translate("Cli", "%n clip(s) written to %1", nullptr, int(result.clips.size()))
                         .arg(QDir::toNativeSeparators(QDir(outDir).absolutePath()))
                     + QLatin1Char('\n'));
        }
        if (result.skipped.isEmpty())
            return ExitOk;
        // The others are written; a script must still notice that the library is incomplete.
        writeErr(QCoreApplication::translate("Cli", "warning: the source files of %n take(s) are missing, their clips were not exported: %1",
                                             nullptr, int(result.skipped.size()))
                     .arg(someNames(result.skipped))
                 + QLatin1Char('\n'));
        return ExitBadInput;
    }
};

const CliRegistration<ExportCommand> registration;

} // namespace
} // namespace mocapcut::cli
