// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli project new|add|detect|show|clips|import-truth|cache|stats: segment a library of takes from scripts.
#include "clicache.h"
#include "clicommand.h"
#include "cliproject.h"
#include "clitake.h"
#include "projectclips.h"
#include "projectstats.h"

#include "analysis/bonedirections.h"
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "analysis/detectorsupport.h"
#include "analysis/evaluation.h"
#include "library/cachedlibrary.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "project/projectlock.h"
#include "library/takefilter.h"
#include "library/takesummary.h"
#include "io/jsontextwriter.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
#include "io/takeformat.h"
#include "retrieval/detectorchooser.h"

#include <algorithm>
#include <tuple>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSet>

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

/**
 * Opens P into project from its feature caches (analysing the takes without one first):
 * the takes have no motion and no features; withFeatures() puts a take's in when a verb
 * needs them. Prints the error and returns false when the project file cannot be read.
 */
bool openProject(const QCommandLineParser &parser, const QString &path, Project &project, CachedProject &cache)
{
    ProjectCacheOptions options;
    if (cacheOptionsFromParser(parser, options) != ExitOk)
        return false;
    if (!openCachedForCli(path, options, cache))
        return false;
    applyLoadedProject(project, cache.loaded);
    return true;
}

/**
 * Puts the cached features of take d into it (adopt: the cuts stay, the undo stack is
 * cleared, which a CLI run does not need); false when the take has no cache or no features.
 * With samples, also reads the library detector's samples into *samples.
 */
bool withFeatures(CachedProject &cache, const Project &project, MotionDocument &d, std::shared_ptr<const LabelSamples> *samples = nullptr)
{
    CachedTake cached;
    if (!readCachedParts(cache, project.indexOf(&d), CacheFeatures | (samples ? CacheLabelSamples : 0), cached) || !cached.features)
        return false;
    TakeData data = d.data();
    data.features = std::move(cached.features);
    d.adopt(std::move(data));
    if (samples && cached.labelSamples
        && (!cached.labelSamples->hasSplitPoints || cached.labelSamples->changePointRatios.size() != cached.labelSamples->changePoints.size())) {
        // A cache written before split points or the change points' ratios were kept: computed from its features.
        auto s = std::make_shared<LabelSamples>(*cached.labelSamples);
        LabelLibrary::completeFromFeatures(*d.features(), *s);
        cached.labelSamples = std::move(s);
    }
    if (samples)
        *samples = std::move(cached.labelSamples);
    return true;
}

/** Drops the features again: a thousand takes' bone angles need not be held at once. */
void withoutFeatures(MotionDocument &d)
{
    TakeData data = d.data();
    data.features.reset();
    data.detection.reset();
    d.adopt(std::move(data));
}

/** The reason a take has no features, for an error line. */
QString noFeaturesReason(const MotionDocument &d)
{
    if (!d.featureMessage().isEmpty())
        return d.featureMessage();
    if (d.sourceState() == SourceState::Missing)
        return QCoreApplication::translate("Cli", "skipped: its source file is missing");
    return d.source().stateMessage.isEmpty() ? QCoreApplication::translate("Cli", "no bone-angle features") : d.source().stateMessage;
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
bool selectTakes(const QCommandLineParser &parser, const QString &path, const Project &project, QList<MotionDocument *> &out)
{
    if (!parser.isSet(QStringLiteral("take"))) {
        out = project.takes();
        return true;
    }
    const QString want = parser.value(QStringLiteral("take"));
    for (int i = 0; i < project.takeCount(); ++i)
        if (takeMatches(*project.take(i), i, want))
            out << project.take(i);
    if (out.isEmpty()) { // as loop: the project decides, not the command line (exit 2)
        writeErr(QCoreApplication::translate("Cli", "%1: the project has no take '%2'").arg(path, want) + QLatin1Char('\n'));
        return false;
    }
    return true;
}

/** MotionDocument::frameTime() of a take that is not in a Project (no motion read). */
double frameTimeOf(const TakeData &t)
{
    if (t.take.motion.frameTime() > 0)
        return t.take.motion.frameTime();
    return t.features ? t.features->frameTime : t.frameTime;
}

const char *curationId(CurationState s)
{
    switch (s) {
    case CurationState::Curated: return "curated";
    case CurationState::Proposed: return "proposed";
    case CurationState::Uncurated: break;
    }
    return "uncurated";
}

/** One clip of a take in `project show`: its range, label, and the library's suggestion for it. */
void writeClipSummary(JsonTextWriter &w, const Clip &c, double frameTime, const SuggestedLabels &suggestions)
{
    w.beginObject();
    w.member(QLatin1String("end"), c.last);
    w.member(QLatin1String("excluded"), c.excluded);
    w.member(QLatin1String("frames"), c.frameCount());
    w.member(QLatin1String("index"), c.index + 1);
    w.member(QLatin1String("label"), c.label);
    w.member(QLatin1String("seconds"), tidy(c.frameCount() * frameTime));
    w.member(QLatin1String("start"), c.first);
    // The library detector's suggestion for the clip, also once a label is set, so a
    // script can tell accepted suggestions from labels typed by hand.
    if (const SuggestedLabel *g = dominantSuggestion(suggestions, c.first, c.last)) {
        w.key(QLatin1String("suggestion"));
        w.beginObject();
        w.member(QLatin1String("confidence"), tidy(g->confidence));
        w.member(QLatin1String("label"), g->label);
        w.endObject();
    }
    w.endObject();
}

void writeCutsSummary(JsonTextWriter &w, const CutList &cuts)
{
    w.beginArray();
    for (const Cut &c : cuts.cuts()) {
        w.beginObject();
        w.member(QLatin1String("frame"), c.frame);
        w.member(QLatin1String("state"), c.isConfirmed() ? QLatin1String("confirmed") : QLatin1String("candidate"));
        w.endObject();
    }
    w.endArray();
}

void writeDetectionSummary(JsonTextWriter &w, const DetectionParams &p)
{
    w.beginObject();
    w.member(QLatin1String("cutoffHz"), p.cutoffHz);
    w.member(QLatin1String("method"), p.method);
    w.member(QLatin1String("minGapSeconds"), p.minGapSeconds);
    w.member(QLatin1String("param"), p.param);
    w.endObject();
}

void writeSourceSummary(JsonTextWriter &w, const TakeData &d)
{
    w.beginObject();
    if (!d.source.stateMessage.isEmpty())
        w.member(QLatin1String("message"), d.source.stateMessage);
    w.member(QLatin1String("path"), d.source.absolutePath);
    w.member(QLatin1String("sha256"), QLatin1String(d.source.sha256));
    w.member(QLatin1String("state"), stateId(d.source.state));
    w.endObject();
}

/** One take of `project show`, keys in QJsonDocument's (sorted) order. */
void writeTakeSummary(JsonTextWriter &w, const TakeData &d)
{
    w.beginObject();
    w.key(QLatin1String("clips"));
    w.beginArray();
    const double frameTime = frameTimeOf(d);
    for (int i = 0; i < d.cuts.clipCount(); ++i)
        writeClipSummary(w, d.cuts.clip(i), frameTime, d.suggestions);
    w.endArray();
    if (const double confidence = proposalConfidence(d.proposal); confidence >= 0.0) {
        w.member(QLatin1String("confidence"), tidy(confidence));
    }
    int confirmed = 0;
    for (const Cut &c : d.cuts.cuts())
        confirmed += c.isConfirmed() ? 1 : 0;
    w.member(QLatin1String("confirmedCuts"), confirmed);
    w.member(QLatin1String("curation"), QLatin1String(curationId(curationStateOf(d))));
    w.key(QLatin1String("cuts"));
    writeCutsSummary(w, d.cuts);
    w.key(QLatin1String("detection"));
    writeDetectionSummary(w, d.params);
    if (d.editedMs > 0) {
        w.member(QLatin1String("edited"), QDateTime::fromMSecsSinceEpoch(d.editedMs).toUTC().toString(Qt::ISODateWithMs));
    }
    w.member(QLatin1String("frameTime"), frameTime);
    w.member(QLatin1String("frames"), d.cuts.frameCount());
    w.member(QLatin1String("name"), d.name);
    w.key(QLatin1String("source"));
    writeSourceSummary(w, d);
    w.endObject();
}

/**
 * Writes the JSON summary of `project show` to stdout as it goes (JsonTextWriter): the text
 * QJsonDocument would make of the same objects, keys in its (sorted) order. From the takes
 * as read (no Project of a thousand documents is built only to be listed). Only the takes
 * the filter matches are listed (the Takes panel's rule); the labels are the whole project's.
 */
void writeProjectSummary(const CachedProject &cache, const TakeFilter &filter)
{
    const LoadedProject &project = cache.loaded;
    JsonTextWriter w([](const QByteArray &text) { writeOut(text); });
    w.beginObject();
    w.member(QLatin1String("formatVersion"), project.data.formatVersion);
    w.key(QLatin1String("labels"));
    w.beginArray();
    std::vector<const CutList *> cuts;
    for (const TakeData &t : project.data.takes)
        cuts.push_back(&t.cuts);
    for (const QString &label : labelVocabularyOf(cuts, project.data.extraLabels))
        w.value(label);
    w.endArray();
    w.member(QLatin1String("path"), project.path);
    w.key(QLatin1String("takes"));
    w.beginArray();
    for (size_t t = 0; t < project.data.takes.size(); ++t) {
        const TakeData &d = project.data.takes[t];
        // The whole summary (labels, the text words are looked up in) only when filtering.
        if (!filter.isEmpty() && !filter.matches(summarizeTake(d)))
            continue;
        writeTakeSummary(w, d);
    }
    w.endArray();
    w.endObject();
    w.flush();
}

/**
 * The library of the project's curated takes (read from their caches); without one, says so on
 * stderr and gives an empty library (the change points then stay, as in `project detect`).
 */
LabelLibrary libraryOrMessage(CachedProject &cache)
{
    LabelLibrary library = LabelLibrary::build(cachedCuratedTakes(cache));
    if (library.isEmpty())
        writeErr(QCoreApplication::translate("Cli", "the project has no curated take (confirmed cuts and labelled clips) to learn from; "
                                                    "using the change-point detector")
                 + QLatin1Char('\n'));
    return library;
}

/**
 * The library's proposal for a take just read (motion and features in memory), as the editor
 * makes it; the take's name joins otherPerformers when its labels come from other people's takes.
 */
EditResult proposeWithLibrary(const LabelLibrary &library, MotionDocument &doc, QStringList &otherPerformers)
{
    const BoneMap &map = doc.features()->boneMap;
    const LibraryProposal proposal = library.propose(*doc.features(), computeBoneDirections(doc.take(), map), restBoneLengths(doc.take(), map));
    if (proposal.labelledFromOtherPerformersOnly())
        otherPerformers << doc.name();
    return applyLibraryProposal(doc, proposal);
}

/** What a library run over a project's takes is for. */
enum class LibraryRun {
    Detect, ///< `project detect --method library`: takes without a confirmed cut; the labels set as well as suggested
    Renew,  ///< curation changed (`import-truth`): as the editor renews them, suggestions only
};

class ProjectCommand : public CliCommand {
public:
    QString name() const override { return QStringLiteral("project"); }
    QString summary() const override
    {
        return QCoreApplication::translate("Cli", "Create and segment a project (library of takes): new, add, detect, show, clips, import-truth, cache, stats.");
    }
    QString synopsis() const override { return QStringLiteral("new|add|detect|show|clips|import-truth|cache|stats PROJECT [TAKE...]"); }
    void addOptions(QCommandLineParser &parser) const override
    {
        parser.addPositionalArgument(QStringLiteral("ACTION"),
                                     QCoreApplication::translate("Cli",
                                                                 "new PROJECT: create an empty project file.\n"
                                                                 "add PROJECT TAKE...: add takes (a folder: every take below it), proposed by the project's detector (learned from its curated takes once it has one, "
                                                                 "else the change points; --method chooses another, --no-detect none).\n"
                                                                 "detect PROJECT: replace candidates with a new detection run, keeping confirmed cuts.\n"
                                                                 "show PROJECT [--filter TEXT]: print a JSON summary of takes, cuts and clips.\n"
                                                                 "clips PROJECT [--label L] [--json]: every clip labelled L across the takes (every labelled clip without --label): take, frames, length, loop.\n"
                                                                 "import-truth PROJECT --gt-dir DIR: confirmed cuts and clip labels from ground truth, as if curated by hand; as in the editor, the "
                                                                 "takes not curated that the library proposed, or whose change-point candidates nobody confirmed or labelled, are then "
                                                                 "proposed again from the curated ones (--no-detect keeps what they have).\n"
                                                                 "cache PROJECT [--rebuild]: build the feature cache of every take (show, similar and detect read it instead of the takes).\n"
                                                                 "stats PROJECT [--json]: how the proposals did on the curated takes: cuts kept, moved, deleted, inserted, labels accepted."),
                                     QStringLiteral("new|add|detect|show|clips|import-truth|cache|stats"));
        parser.addPositionalArgument(QStringLiteral("PROJECT"), QCoreApplication::translate("Cli", "The project file (.mocapcut)."));
        addDetectionOptions(parser, MethodChoice::OneOrLibrary);
        parser.addOption(QCommandLineOption(QStringLiteral("gt-dir"),
                                            QCoreApplication::translate("Cli", "import-truth: directory of ground-truth JSON files named after the takes."),
                                            QStringLiteral("DIR")));
        parser.addOption(QCommandLineOption(QStringLiteral("take"),
                                            QCoreApplication::translate("Cli", "detect: only this take (name, file name or 1-based index)."),
                                            QStringLiteral("T")));
        parser.addOption(QCommandLineOption(QStringLiteral("filter"),
                                            QCoreApplication::translate("Cli", "show: only the takes the editor's take filter shows for TEXT (every word matches the name, "
                                                                               "the source path or a clip label, or is a state: curated, uncurated, proposed, missing, changed)."),
                                            QStringLiteral("TEXT")));
        parser.addOption(QCommandLineOption(QStringLiteral("no-detect"), QCoreApplication::translate("Cli", "add: do not detect candidates; import-truth: do not propose the other takes again.")));
        parser.addOption(QCommandLineOption(QStringLiteral("force"), QCoreApplication::translate("Cli", "new: replace an existing file.")));
        parser.addOption(QCommandLineOption(QStringLiteral("rebuild"), QCoreApplication::translate("Cli", "cache: analyse every take again, ignoring the existing cache.")));
        parser.addOption(QCommandLineOption(QStringLiteral("json"), QCoreApplication::translate("Cli", "stats, clips: print JSON instead of a table.")));
        parser.addOption(QCommandLineOption(QStringLiteral("label"),
                                            QCoreApplication::translate("Cli", "clips: only the clips with this label (case is ignored)."),
                                            QStringLiteral("L")));
        addCacheOptions(parser);
    }

    int run(const QCommandLineParser &parser, const CliContext &context) const override
    {
        if (context.files.size() < 2)
            return usageError(QCoreApplication::translate("Cli", "project needs an action (new, add, detect, show, clips, import-truth, cache, stats) and a PROJECT file"));
        const QString action = context.files[0];
        QString path = QFileInfo(context.files[1]).absoluteFilePath();
        const QStringList rest = context.files.mid(2);
        // A project named without its suffix (project new lib, project add lib …) is lib.mocapcut,
        // the name the editor's project dialogs list; so is one named after a folder beside it
        // (project new takes, with takes/ holding the takes).
        const QFileInfo given(context.files[1]);
        const QString suffix = given.suffix().toLower();
        if (suffix.isEmpty()
            && (!given.exists() || (given.isDir() && (action == QLatin1String("new") || QFileInfo::exists(path + QStringLiteral(".mocapcut")))))) {
            path += QStringLiteral(".mocapcut");
        } else if ((given.isDir() && suffix != QLatin1String("mocapcut")) || TakeFormat::forSuffix(suffix) || suffix == QLatin1String("asf")) {
            // A newcomer's mistake: the take (or its folder) first, the project after it.
            const QString example = action == QLatin1String("add")            ? QStringLiteral("project add PROJECT TAKE\u2026")
                                    : action == QLatin1String("import-truth") ? QStringLiteral("project import-truth PROJECT --gt-dir DIR")
                                                                              : QStringLiteral("project %1 PROJECT").arg(action);
            return usageError(QCoreApplication::translate("Cli", "%1 is %2, not a project: the project file (.mocapcut) comes first, as in %3")
                                  .arg(context.files[1],
                                       given.isDir() ? QCoreApplication::translate("Cli", "a folder") : QCoreApplication::translate("Cli", "a take"),
                                       example));
        }
        // The actions that write the project or its cache wait for no editor to have it open.
        ProjectLock lock(path);
        const QStringList writers{QStringLiteral("new"), QStringLiteral("add"), QStringLiteral("detect"), QStringLiteral("import-truth"), QStringLiteral("cache")};
        if (writers.contains(action))
            if (const int code = lockForWriting(lock))
                return code;
        if (action == QLatin1String("new"))
            return create(parser, path, rest);
        if (action == QLatin1String("add"))
            return add(parser, path, rest);
        if (action == QLatin1String("detect"))
            return detect(parser, path, rest);
        if (action == QLatin1String("show"))
            return show(parser, path, rest);
        if (action == QLatin1String("clips"))
            return clips(parser, path, rest);
        if (action == QLatin1String("cache"))
            return cache(parser, path, rest);
        if (action == QLatin1String("import-truth"))
            return importTruth(parser, path, rest);
        if (action == QLatin1String("stats")) {
            if (!rest.isEmpty())
                return usageError(QCoreApplication::translate("Cli", "project stats takes no TAKE arguments"));
            return printProposalStats(path, parser.isSet(QStringLiteral("json")));
        }
        return usageError(QCoreApplication::translate("Cli", "unknown project action '%1'; use new, add, detect, show, clips, import-truth, cache or stats").arg(action));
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
            return usageError(parser.isSet(QStringLiteral("gt-dir"))
                                  ? QCoreApplication::translate("Cli", "project add needs at least one TAKE (--gt-dir is for project import-truth)")
                                  : QCoreApplication::translate("Cli", "project add needs at least one TAKE"));
        DetectionParams params;
        if (const int code = detectionParamsFromOptions(parser, params, MethodChoice::OneOrLibrary))
            return code;
        Project project;
        CachedProject cache;
        if (!openProject(parser, path, project, cache))
            return ExitBadInput;
        // The detector the editor gives an added take; --method chooses another.
        QString method = parser.isSet(QStringLiteral("method")) ? params.method
                                                                : detectorForNewTake(curatedTakeCount(project), QString::fromLatin1(ChangePointDetector::kId));
        if (!parser.isSet(QStringLiteral("method")) && !parser.isSet(QStringLiteral("no-detect")) && curatedTakeCount(project) >= 2) {
            // Automatic: the detector the curated takes favour, each held out from the others.
            const DetectorChoice choice = automaticChoiceForCli(cache, cachedCuratedTakes(cache));
            method = choice.method;
            if (!parser.isSet(QStringLiteral("param")))
                params.param = choice.param;
        }
        std::optional<LabelLibrary> library;
        if (method == QLatin1String(kLibraryMethodId) && !parser.isSet(QStringLiteral("no-detect")))
            library = libraryOrMessage(cache);
        // Read with the change points when the library proposes: its proposal replaces them.
        params.method = method == QLatin1String(kLibraryMethodId) ? QString::fromLatin1(ChangePointDetector::kId) : method;
        int code = ExitOk;
        // A folder stands for every take below it, as for detect: libraries keep their takes in
        // folders (one per performer), and a shell glob does not reach into subfolders.
        QStringList files;
        QSet<QString> fromFolders; // counted, not named, when already in the project: adding a folder again picks up its new takes
        for (const QString &t : takes) {
            if (!QFileInfo(t).isDir()) {
                files << t;
                continue;
            }
            const QStringList found = takeFilesBelow(t);
            if (found.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: no take in this folder or below it (MocapCut reads %2 files)")
                             .arg(t, takeSuffixList())
                         + QLatin1Char('\n'));
                code = ExitBadInput;
            }
            files << found;
            fromFolders.unite(QSet<QString>(found.cbegin(), found.cend()));
        }
        int skippedInFolders = 0;
        QStringList otherPerformers;
        for (const QString &t : std::as_const(files)) {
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
            if (skipped && fromFolders.contains(t))
                ++skippedInFolders;
            else if (skipped)
                writeErr(QCoreApplication::translate("Cli", "%1: already in the project, skipped").arg(t) + QLatin1Char('\n'));
            for (TakeData &data : added) {
                if (!data.features)
                    writeErr(QCoreApplication::translate("Cli", "warning: %1: %2").arg(data.name, data.featureMessage) + QLatin1Char('\n'));
                data.name = project.uniqueTakeName(data.name, data.source.absolutePath);
                // Analysed once: the cache is written now, and the motion is not kept.
                QString why;
                if (!writeTakeCache(cacheFilePath(cache.cacheDir, data.source.sha256, cacheKeyOf(data)), data, &why))
                    writeErr(QCoreApplication::translate("Cli", "note: %1").arg(why) + QLatin1Char('\n'));
                MotionDocument *doc = project.take(project.addTake(std::move(data)));
                if (library && !library->isEmpty() && doc->features())
                    if (const EditResult r = proposeWithLibrary(*library, *doc, otherPerformers); !r.ok())
                        writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(doc->name(), r.reason) + QLatin1Char('\n'));
                writeOut(QCoreApplication::translate("Cli", "%1: %2 frames, %n cut(s)", nullptr, doc->cutCount())
                             .arg(doc->name()).arg(doc->frameCount())
                         + QLatin1Char('\n'));
                TakeData kept = doc->data();
                kept.take = Take();
                kept.features.reset();
                kept.detection.reset();
                doc->adopt(std::move(kept));
            }
        }
        if (skippedInFolders > 0)
            writeErr(QCoreApplication::translate("Cli", "%n take file(s) below the folders given already in the project, skipped", nullptr, skippedInFolders)
                     + QLatin1Char('\n'));
        writeErr(labelsFromOtherPerformersNote(otherPerformers));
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
        CachedProject cache;
        if (!openProject(parser, path, project, cache))
            return ExitBadInput;
        QList<MotionDocument *> docs;
        if (!selectTakes(parser, path, project, docs))
            return ExitBadInput;
        bool changed = false;
        if (options.method == QLatin1String(kLibraryMethodId)) {
            const int code = detectWithLibrary(project, cache, docs, changed);
            if ((changed || project.isModified()) && !save(project, path))
                return ExitBadInput;
            return code;
        }
        int code = ExitOk;
        for (MotionDocument *d : std::as_const(docs)) {
            if (!withFeatures(cache, project, *d)) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), noFeaturesReason(*d)) + QLatin1Char('\n'));
                code = ExitBadInput;
                continue;
            }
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
            changed = changed || d->isModified();
            withoutFeatures(*d);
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
        if ((changed || project.isModified()) && !save(project, path))
            return ExitBadInput;
        return code;
    }

    /**
     * Proposals of the project's curated takes for the selected takes: the candidates replaced
     * (confirmed cuts stay). LibraryRun::Detect skips takes with a confirmed cut and also sets the
     * suggested labels on clips that have none; LibraryRun::Renew gives suggestions only, as a
     * take added or renewed in the editor gets them. Without a curated take: a message and the
     * change-point detector.
     */
    static int detectWithLibrary(Project &project, CachedProject &cache, const QList<MotionDocument *> &docs, bool &changed,
                                 LibraryRun run = LibraryRun::Detect)
    {
        const bool setLabels = run == LibraryRun::Detect;
        const LabelLibrary library = libraryOrMessage(cache);
        int code = ExitOk;
        QStringList otherPerformers;
        for (MotionDocument *d : docs) {
            const auto &cuts = d->cutList().cuts();
            if (run == LibraryRun::Detect && std::any_of(cuts.begin(), cuts.end(), [](const Cut &c) { return c.isConfirmed(); }))
                continue;
            std::shared_ptr<const LabelSamples> samples;
            if (!withFeatures(cache, project, *d, &samples) || !samples) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), noFeaturesReason(*d)) + QLatin1Char('\n'));
                code = ExitBadInput;
                continue;
            }
            if (library.isEmpty()) {
                DetectionParams p = d->detectionParams();
                p.method = QString::fromLatin1(ChangePointDetector::kId);
                d->setDetectionParams(p, true);
            } else {
                const LibraryProposal proposal = library.propose(*samples);
                if (proposal.labelledFromOtherPerformersOnly())
                    otherPerformers << d->name();
                // As in the editor: method "library", the labels also kept as suggestions.
                const EditResult r = applyLibraryProposal(*d, proposal);
                if (!r.ok()) {
                    writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), r.reason) + QLatin1Char('\n'));
                    code = ExitBadInput;
                    continue;
                }
                // A label the user dismissed for a clip is not set on it either.
                const DismissedSuggestions &dismissed = d->dismissedSuggestions();
                for (int i = 0; setLabels && i < static_cast<int>(proposal.clips.size()) && i < d->cutList().clipCount(); ++i) {
                    const QString &label = proposal.clips[static_cast<size_t>(i)].label;
                    const DismissedSuggestion clipLabel{d->cutList().clipFirst(i), d->cutList().clipLast(i), label};
                    if (!label.isEmpty() && d->cutList().clipAttributes(i).label.isEmpty()
                        && !std::binary_search(dismissed.begin(), dismissed.end(), clipLabel))
                        d->setClipLabel(i, label);
                }
            }
            changed = changed || d->isModified();
            withoutFeatures(*d);
            int labelled = 0;
            for (const ClipAttributes &a : d->cutList().allClipAttributes())
                labelled += a.label.isEmpty() ? 0 : 1;
            const QString clips = setLabels ? QCoreApplication::translate("Cli", "%n labelled clip(s)", nullptr, labelled)
                                            : QCoreApplication::translate("Cli", "%n suggested label(s)", nullptr, int(d->suggestions().size()));
            writeOut(QCoreApplication::translate("Cli", "%1: %n candidate(s), %2", nullptr, d->cutCount()).arg(d->name(), clips) + QLatin1Char('\n'));
        }
        writeErr(labelsFromOtherPerformersNote(otherPerformers));
        return code;
    }

    /**
     * For every take with DIR/<take>.json: confirmed cuts at the true cuts and the clip labels
     * from the segments. A file that does not fit its take stops the import (nothing saved).
     */
    static int importTruth(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty()) {
            // A newcomer's guess: the ground-truth folder as the second argument.
            if (rest.size() == 1 && QFileInfo(rest.first()).isDir() && !parser.isSet(QStringLiteral("gt-dir")))
                return usageError(QCoreApplication::translate("Cli", "project import-truth takes the ground-truth folder as an option: --gt-dir %1")
                                      .arg(rest.first()));
            return usageError(QCoreApplication::translate("Cli", "project import-truth takes no TAKE arguments"));
        }
        if (!parser.isSet(QStringLiteral("gt-dir")))
            return usageError(QCoreApplication::translate("Cli", "project import-truth needs --gt-dir DIR"));
        const QDir dir(parser.value(QStringLiteral("gt-dir")));
        if (!dir.exists()) {
            writeErr(QCoreApplication::translate("Cli", "%1: no such directory").arg(dir.path()) + QLatin1Char('\n'));
            return ExitBadInput;
        }
        Project project;
        CachedProject cache;
        if (!openProject(parser, path, project, cache))
            return ExitBadInput;
        std::vector<std::pair<MotionDocument *, CutList>> imports;
        QSet<QString> used; // the files that name a take: the others are said below
        for (MotionDocument *d : project.takes()) {
            const QString base = d->source().absolutePath.isEmpty() ? d->name() : QFileInfo(d->source().absolutePath).completeBaseName();
            const QString file = dir.filePath(base + QStringLiteral(".json"));
            if (!QFileInfo::exists(file))
                continue;
            used.insert(base + QStringLiteral(".json"));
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
        // What the library learns from a take: whether it is curated, its confirmed cuts and labels
        // (a loop or an exclusion dropped by the import teaches it nothing new).
        const auto curatedContent = [](const MotionDocument &take) {
            CuratedTake c;
            curatedCutsAndLabels(take.cutList(), c);
            return std::make_tuple(isCurated(take), c.cuts, c.clipLabels);
        };
        bool curationChanged = false;
        for (auto &[d, cuts] : imports) {
            const auto before = curatedContent(*d);
            if (const QString why = applyCuratedCuts(*d, cuts); !why.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), why) + QLatin1Char('\n'));
                return ExitBadInput;
            }
            writeOut(QCoreApplication::translate("Cli", "%1: %n confirmed cut(s) and their clip labels from the ground truth", nullptr, cuts.cutCount())
                         .arg(d->name())
                     + QLatin1Char('\n'));
            // The library reads the curated takes from the opened project's records.
            cache.loaded.data.takes[static_cast<size_t>(project.indexOf(d))].cuts = d->cutList();
            curationChanged = curationChanged || curatedContent(*d) != before;
        }
        // A take that cannot be proposed again is said, not an error: the import is done and saved.
        if (curationChanged && !parser.isSet(QStringLiteral("no-detect")))
            renewProposals(project, cache);
        if (imports.empty()) {
            // Nothing imported (the takes' folder given by mistake, files named otherwise): a
            // script must not go on as if the takes were curated.
            writeErr(QCoreApplication::translate("Cli", "%1: no ground truth file matches a take of the project (a file is named after its "
                                                        "take's file: 13_29.json for 13_29.bvh); nothing was imported")
                         .arg(dir.path())
                     + QLatin1Char('\n'));
            return ExitBadInput;
        } else {
            // A file named after no take (a typo, a take not added yet) was skipped without a
            // word: among hundreds of files the curator never learnt that a take stayed uncurated.
            QStringList unmatched;
            for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
                if (!used.contains(name))
                    unmatched << name;
            if (!unmatched.isEmpty()) {
                writeErr(QCoreApplication::translate("Cli", "note: %n file(s) in %1 match no take of the project (a file is named after its take's file) and were skipped: %2",
                                                     nullptr, int(unmatched.size()))
                             .arg(dir.path(), someNames(unmatched))
                         + QLatin1Char('\n'));
            }
        }
        if (project.isModified() && !save(project, path))
            return ExitBadInput;
        return ExitOk;
    }

    /**
     * After the curation changed, what the editor does: every take renewsWithCuration() says
     * curating renews (not curated; the library's proposals, or change-point candidates nobody
     * has confirmed or labelled) is proposed again by the detector a take added now would get,
     * so `project add` of every take then `import-truth` of some leaves the others proposed
     * from those. The Automatic choice applies to the change points' takes; the library's keep it.
     */
    static void renewProposals(Project &project, CachedProject &cache)
    {
        const int curated = curatedTakeCount(project);
        if (curated < kMinimumCuratedTakes)
            return;
        std::vector<std::pair<MotionDocument *, bool>> renewed; // the take, and whether the library proposed it
        for (MotionDocument *d : project.takes())
            if (d->sourceState() != SourceState::Missing && renewsWithCuration(*d))
                renewed.emplace_back(d, d->detectionParams().method == QLatin1String(kLibraryMethodId));
        if (renewed.empty())
            return;
        DetectorChoice choice;
        choice.method = detectorForNewTake(curated, QString::fromLatin1(ChangePointDetector::kId));
        const bool anyAutomatic = std::any_of(renewed.begin(), renewed.end(), [](const auto &r) { return !r.second; });
        if (anyAutomatic && curated >= 2)
            choice = automaticChoiceForCli(cache, cachedCuratedTakes(cache));
        QList<MotionDocument *> byLibrary;
        for (const auto &[d, library] : renewed) {
            if (library || choice.method == QLatin1String(kLibraryMethodId)) {
                byLibrary << d;
                continue;
            }
            // Automatic chose the change points: as the editor, the choice's sensitivity.
            DetectionParams params = d->detectionParams();
            params.method = choice.method;
            params.param = choice.param;
            if (params == d->detectionParams())
                continue;
            const EditResult r = withFeatures(cache, project, *d) ? d->setDetectionParams(params, true) : EditResult{noFeaturesReason(*d), {}};
            withoutFeatures(*d);
            if (!r.ok())
                writeErr(QCoreApplication::translate("Cli", "%1: %2").arg(d->name(), r.reason) + QLatin1Char('\n'));
        }
        if (byLibrary.isEmpty())
            return;
        writeOut(QCoreApplication::translate("Cli", "%n take(s) not curated yet proposed again, learned from %1:", nullptr, int(byLibrary.size()))
                     .arg(QCoreApplication::translate("Cli", "%n curated take(s)", nullptr, curated))
                 + QLatin1Char('\n'));
        bool changed = false;
        detectWithLibrary(project, cache, byLibrary, changed, LibraryRun::Renew);
    }

    static int show(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project show takes no TAKE arguments"));
        ProjectCacheOptions options;
        if (cacheOptionsFromParser(parser, options) != ExitOk)
            return ExitBadInput; // as every verb that opens a project
        CachedProject cache;
        if (!openCachedForCli(path, options, cache))
            return ExitBadInput;
        // formatVersion is the file's before migration (what ProjectReader::peekVersion() says).
        writeProjectSummary(cache, TakeFilter(parser.value(QStringLiteral("filter"))));
        return ExitOk;
    }

    /** The labelled clips across the takes (--label: with that label), from the cut lists and the caches' frame times. */
    static int clips(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project clips takes no TAKE arguments; use --label"));
        ProjectCacheOptions options;
        if (cacheOptionsFromParser(parser, options) != ExitOk)
            return ExitBadInput;
        CachedProject cache;
        if (!openCachedForCli(path, options, cache))
            return ExitBadInput;
        return printLibraryClips(cache.loaded, parser.value(QStringLiteral("label")), parser.isSet(QStringLiteral("json")));
    }

    /** Builds (with --rebuild: rebuilds) the feature cache of every readable take, with a progress line. */
    static int cache(const QCommandLineParser &parser, const QString &path, const QStringList &rest)
    {
        if (!rest.isEmpty())
            return usageError(QCoreApplication::translate("Cli", "project cache takes no TAKE arguments"));
        ProjectCacheOptions options;
        if (const int code = cacheOptionsFromParser(parser, options, parser.isSet(QStringLiteral("rebuild"))))
            return code;
        CachedProject cache;
        if (!openCachedForCli(path, options, cache))
            return ExitBadInput;
        int cached = 0, missing = 0;
        for (const QString &f : std::as_const(cache.cacheFiles))
            cached += f.isEmpty() ? 0 : 1;
        for (const TakeData &t : cache.loaded.data.takes)
            missing += t.source.state == SourceState::Missing ? 1 : 0;
        const int takes = static_cast<int>(cache.loaded.data.takes.size());
        writeOut(QCoreApplication::translate("Cli", "%1: %n take(s), %2 with a feature cache, %3 missing, in %4", nullptr, takes)
                     .arg(QDir::toNativeSeparators(path)).arg(cached).arg(missing).arg(QDir::toNativeSeparators(cache.cacheDir))
                 + QLatin1Char('\n'));
        return cache.pending.empty() ? int(ExitOk) : int(ExitBadInput);
    }
};

const CliRegistration<ProjectCommand> registration;

} // namespace
} // namespace mocapcut::cli
