// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli loop TAKE_OR_PROJECT [--take T] (--clip N | --range A:B) [--cycles K] [--json]:
// the whole number of cycles inside a clip whose seam (last frame -> first frame) is smoothest.
#include "clicommand.h"
#include "cliproject.h"
#include "clitake.h"

#include "analysis/loopfinder.h"
#include "analysis/posedistance.h"
#include "document/project.h"
#include "project/projectio.h"
#include "io/seamblend.h"
#include "io/takeformat.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace mocapcut::cli {
namespace {

class LoopCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("loop"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Find the whole number of cycles inside a clip whose seam (last frame to first frame) is smoothest.");
    }
    QString synopsis() const override { return QStringLiteral("TAKE_OR_PROJECT"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("TAKE_OR_PROJECT"),
                                     QCoreApplication::translate("Cli", "A project (.mocapcut): its clips as segmented. A take (%1): "
                                                                        "its clips as the detector cuts them.")
                                         .arg(takeSuffixList()));
        parser.addOption(QCommandLineOption(QStringLiteral("take"),
                                            QCoreApplication::translate("Cli", "Project only: the take the clip is in (name, file name or 1-based index; default the first)."),
                                            QStringLiteral("T")));
        parser.addOption(QCommandLineOption(QStringLiteral("clip"),
                                            QCoreApplication::translate("Cli", "The clip to loop (1-based, as the clip list numbers them)."),
                                            QStringLiteral("N")));
        parser.addOption(QCommandLineOption(QStringLiteral("range"),
                                            QCoreApplication::translate("Cli", "Instead of --clip: loop inside frames A to B (0-based, inclusive)."),
                                            QStringLiteral("A:B")));
        parser.addOption(QCommandLineOption(QStringLiteral("cycles"),
                                            QCoreApplication::translate("Cli", "Whole cycles the loop spans (default: the longest loop whose seam is nearly the smoothest)."),
                                            QStringLiteral("K")));
        parser.addOption(QCommandLineOption(QStringLiteral("blend"),
                                            QCoreApplication::translate("Cli", "Also measure the seam after easing the loop's last N frames into its first (as export's seam blend does)."),
                                            QStringLiteral("N")));
        parser.addOption(QCommandLineOption(QStringLiteral("exhaustive"),
                                            QCoreApplication::translate("Cli", "Also report the smallest seam jump of any loop of at least 0.3 s inside the range (every start and length; slow, for evaluation).")));
        parser.addOption(QCommandLineOption(QStringLiteral("json"), QCoreApplication::translate("Cli", "Print JSON instead of text.")));
        addDetectionOptions(parser);
        addBoneMapOption(parser);
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.size() != 1)
            return usageError(QCoreApplication::translate("Cli", "loop needs exactly one TAKE_OR_PROJECT"));
        const bool hasClip = parser.isSet(QStringLiteral("clip")), hasRange = parser.isSet(QStringLiteral("range"));
        if (hasClip == hasRange)
            return usageError(QCoreApplication::translate("Cli", "loop needs either --clip N or --range A:B"));
        int clipNumber = 0, first = 0, last = 0;
        if (hasClip) {
            bool ok = false;
            clipNumber = parser.value(QStringLiteral("clip")).toInt(&ok);
            if (!ok || clipNumber < 1)
                return usageError(QCoreApplication::translate("Cli", "--clip must be a clip number from 1, not '%1'").arg(parser.value(QStringLiteral("clip"))));
        } else if (!parseFrameRange(parser.value(QStringLiteral("range")), first, last)) {
            return usageError(QCoreApplication::translate("Cli", "--range must be A:B with 0 <= A < B, not '%1'").arg(parser.value(QStringLiteral("range"))));
        }
        LoopOptions options;
        if (parser.isSet(QStringLiteral("cycles"))) {
            bool ok = false;
            options.cycles = parser.value(QStringLiteral("cycles")).toInt(&ok);
            if (!ok || options.cycles < 1)
                return usageError(QCoreApplication::translate("Cli", "--cycles must be a positive number, not '%1'").arg(parser.value(QStringLiteral("cycles"))));
        }
        int blend = 0;
        if (parser.isSet(QStringLiteral("blend"))) {
            bool ok = false;
            blend = parser.value(QStringLiteral("blend")).toInt(&ok);
            if (!ok || blend < 1)
                return usageError(QCoreApplication::translate("Cli", "--blend must be a positive number of frames, not '%1'").arg(parser.value(QStringLiteral("blend"))));
        }
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params))
            return code;

        const QString input = context.files[0];
        Project project;
        const int loaded = isProjectFile(input) ? loadProjectFile(input, project) : loadTakeInput(parser, input, params, project);
        if (loaded != ExitOk)
            return loaded;
        const MotionDocument *doc = pickTake(parser, project, input);
        if (!doc)
            return ExitBadInput;
        if (doc->sourceState() == SourceState::Missing) {
            writeErr(missingSourceError(*doc) + QLatin1Char('\n'));
            return ExitBadInput;
        }
        if (!doc->features()) {
            writeErr(QStringLiteral("%1: %2\n").arg(doc->source().absolutePath, doc->featureMessage()));
            return ExitBadInput;
        }
        QString label;
        if (hasClip) {
            const CutList &cuts = doc->cutList();
            if (clipNumber > cuts.clipCount()) {
                writeErr(QCoreApplication::translate("Cli", "%1: there is no clip %2; take '%3' has %n clip(s)", nullptr, cuts.clipCount())
                             .arg(doc->source().absolutePath).arg(clipNumber).arg(doc->name())
                         + QLatin1Char('\n'));
                return ExitBadInput;
            }
            first = cuts.clipFirst(clipNumber - 1);
            last = cuts.clipLast(clipNumber - 1);
            label = cuts.clipAttributes(clipNumber - 1).label;
        } else if (last >= doc->take().motion.frameCount()) {
            writeErr(QCoreApplication::translate("Cli", "%1: frames %2-%3 are not inside the take (0-%4)")
                         .arg(doc->source().absolutePath).arg(first).arg(last).arg(doc->take().motion.frameCount() - 1)
                     + QLatin1Char('\n'));
            return ExitBadInput;
        }

        QElapsedTimer timer;
        timer.start();
        const LoopProposal loop = findLoop(doc->take(), *doc->features(), first, last, options);
        const qint64 ms = timer.elapsed();
        const BlendedSeam blended = loop.found && blend > 0 ? measureBlend(doc->take(), loop, blend) : BlendedSeam();
        const double smallest = parser.isSet(QStringLiteral("exhaustive")) ? smallestSeamJump(doc->take(), first, last) : -1.0;
        if (parser.isSet(QStringLiteral("json")))
            printJson(*doc, clipNumber, label, first, last, loop, blended, smallest, ms);
        else
            printText(loop, blended);
        return ExitOk;
    }

private:
    /** The seam of the loop after the export's seam blend, and the largest frame step the blend made. */
    struct BlendedSeam {
        int frames = 0;
        double seamJump = 0;
        double largestStep = 0;  ///< over the blended frames and the seam
    };

    static BlendedSeam measureBlend(const Take &source, const LoopProposal &loop, int frames)
    {
        Take blended;
        blended.skeleton = source.skeleton;
        blended.upAxis = source.upAxis;
        blended.motion = loopWithSeamBlend(source, loop.first, loop.last, frames);
        PoseClouds clouds;
        clouds.build(blended.skeleton, blended.motion, blended.upAxis, 0, blended.motion.frameCount() - 1);
        BlendedSeam out;
        const int n = clouds.frameCount();
        out.frames = std::min(frames, (n - 1) / 2);
        out.seamJump = clouds.distance(n - 1, 0);
        out.largestStep = out.seamJump;
        for (int f = n - 1 - out.frames; f < n - 1; ++f)
            out.largestStep = std::max(out.largestStep, clouds.distance(f, f + 1));
        return out;
    }

    /**
     * The smallest pose distance last -> first over every loop [s, e] inside frames
     * [first, last] at least 0.3 s long: what any choice of raw frames could reach.
     */
    static double smallestSeamJump(const Take &take, int first, int last)
    {
        PoseClouds clouds;
        clouds.build(take.skeleton, take.motion, take.upAxis, std::max(1, first), last);
        const int minLength = std::max(2, static_cast<int>(std::lround(0.3 / std::max(1e-3, take.motion.frameTime()))));
        double best = -1;
        for (int s = 0; s < clouds.frameCount(); ++s)
            for (int e = s + minLength - 1; e < clouds.frameCount(); ++e) {
                const double d = clouds.distance(e, s);
                if (best < 0 || d < best)
                    best = d;
            }
        return best;
    }

    /** A take file: its clips are the detector's (as export cuts a take). */
    static int loadTakeInput(const QCommandLineParser &parser, const QString &input, const DetectionParams &params, Project &project)
    {
        if (parser.isSet(QStringLiteral("take")))
            return usageError(QCoreApplication::translate("Cli", "--take is for a project"));
        std::optional<BoneMapNames> boneMap;
        if (const int code = boneMapFromOptions(parser, boneMap))
            return code;
        TakeData data;
        LoadError error;
        const bool detect = parser.isSet(QStringLiteral("clip"));
        if (!loadNewTake(QFileInfo(input).absoluteFilePath(), data, error, detect, {}, params, boneMap)) {
            writeErr(error.toString() + QLatin1Char('\n'));
            return ExitBadInput;
        }
        project.addTake(std::move(data));
        return ExitOk;
    }

    /** The take --take names (the first without it), or nullptr after saying why. */
    static const MotionDocument *pickTake(const QCommandLineParser &parser, const Project &project, const QString &input)
    {
        if (project.takeCount() == 0) {
            writeErr(QCoreApplication::translate("Cli", "%1: the project has no takes").arg(input) + QLatin1Char('\n'));
            return nullptr;
        }
        if (!parser.isSet(QStringLiteral("take")))
            return project.take(0);
        const QString want = parser.value(QStringLiteral("take"));
        if (const int i = findTake(project, want); i >= 0)
            return project.take(i);
        writeErr(QCoreApplication::translate("Cli", "%1: the project has no take '%2'").arg(input, want) + QLatin1Char('\n'));
        return nullptr;
    }

    static void printJson(const MotionDocument &doc, int clipNumber, const QString &label, int first, int last,
                          const LoopProposal &loop, const BlendedSeam &blended, double smallest, qint64 ms)
    {
        QJsonObject root{{QStringLiteral("take"), doc.name()},
                         {QStringLiteral("file"), doc.source().absolutePath},
                         {QStringLiteral("first"), first},
                         {QStringLiteral("last"), last},
                         {QStringLiteral("found"), loop.found},
                         {QStringLiteral("periodicity"), tidy(loop.periodicity)},
                         {QStringLiteral("medianStep"), tidy(loop.medianStep)},
                         {QStringLiteral("medianMetricStep"), tidy(loop.medianMetricStep)},
                         {QStringLiteral("naiveSeamJump"), tidy(loop.naiveSeamJump)},
                         {QStringLiteral("naiveSeamRatio"), tidy(loop.naiveSeamRatio())},
                         {QStringLiteral("ms"), ms}};
        if (smallest >= 0)
            root.insert(QStringLiteral("smallestSeamRatio"), tidy(loop.medianStep > 0 ? smallest / loop.medianStep : 0.0));
        if (clipNumber > 0) {
            root.insert(QStringLiteral("clip"), clipNumber);
            root.insert(QStringLiteral("label"), label);
        }
        if (!loop.found) {
            root.insert(QStringLiteral("reason"), loop.reason);
        } else {
            root.insert(QStringLiteral("periodFrames"), tidy(loop.periodFrames));
            root.insert(QStringLiteral("loop"), QJsonObject{{QStringLiteral("first"), loop.first},
                                                            {QStringLiteral("last"), loop.last},
                                                            {QStringLiteral("frames"), loop.frameCount()},
                                                            {QStringLiteral("cycles"), loop.cycles}});
            root.insert(QStringLiteral("seamJump"), tidy(loop.seamJump));
            root.insert(QStringLiteral("seamRatio"), tidy(loop.seamRatio()));
            root.insert(QStringLiteral("seamMetric"), tidy(loop.seamMetric));
            QJsonArray candidates;
            for (const LoopCandidate &c : loop.candidates)
                candidates.append(QJsonObject{{QStringLiteral("cycles"), c.cycles},
                                              {QStringLiteral("first"), c.first},
                                              {QStringLiteral("last"), c.last},
                                              {QStringLiteral("periodFrames"), tidy(c.periodFrames)},
                                              {QStringLiteral("seamMetric"), tidy(c.seamMetric)}});
            root.insert(QStringLiteral("candidates"), candidates);
            if (blended.frames > 0) {
                const double median = loop.medianStep > 0 ? loop.medianStep : 1.0;
                root.insert(QStringLiteral("blend"), QJsonObject{{QStringLiteral("frames"), blended.frames},
                                                                 {QStringLiteral("seamJump"), tidy(blended.seamJump)},
                                                                 {QStringLiteral("seamRatio"), tidy(blended.seamJump / median)},
                                                                 {QStringLiteral("largestStepRatio"), tidy(blended.largestStep / median)}});
            }
        }
        writeOut(QJsonDocument(root).toJson(QJsonDocument::Indented));
    }

    static void printText(const LoopProposal &loop, const BlendedSeam &blended)
    {
        if (!loop.found) {
            writeOut(loop.reason + QLatin1Char('\n'));
            return;
        }
        writeOut(QCoreApplication::translate("Cli", "loop: frames %1-%2 (%3 frames, %n cycle(s))", nullptr, loop.cycles)
                     .arg(loop.first).arg(loop.last).arg(loop.frameCount())
                 + QLatin1Char('\n'));
        writeOut(QCoreApplication::translate("Cli", "seam jump: %1x the median frame-to-frame change (the clip as cut: %2x)")
                     .arg(loop.seamRatio(), 0, 'f', 2).arg(loop.naiveSeamRatio(), 0, 'f', 2)
                 + QLatin1Char('\n'));
        if (blended.frames > 0 && loop.medianStep > 0)
            writeOut(QCoreApplication::translate("Cli", "with a %n-frame seam blend: %1x (largest step in the blend %2x)", nullptr, blended.frames)
                         .arg(blended.seamJump / loop.medianStep, 0, 'f', 2).arg(blended.largestStep / loop.medianStep, 0, 'f', 2)
                     + QLatin1Char('\n'));
    }
};

const CliRegistration<LoopCommand> registration;

} // namespace
} // namespace mocapcut::cli
