// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectexport.h"

#include "project/libraryclips.h"
#include "document/project.h"

#include "io/takereader.h"

#include <QCoreApplication>
#include <QDir>
#include <deque>
#include <map>
#include <set>

namespace mocapcut {

namespace {
ExportResult missingSource(const MotionDocument &doc)
{
    ExportResult r;
    r.error = QCoreApplication::translate("ClipExporter", "The source of %1 is missing (%2); nothing was exported.")
                  .arg(doc.name(), QDir::toNativeSeparators(doc.source().absolutePath));
    return r;
}

/** A take left out of a project's export: its name and where its file was. */
QString skippedTake(const MotionDocument &doc)
{
    return QCoreApplication::translate("ClipExporter", "%1 (%2)").arg(doc.name(), QDir::toNativeSeparators(doc.source().absolutePath));
}

/**
 * The export of sources, the takes whose source is missing listed as skipped: one missing file
 * among hundreds of takes must not hold the others back. With every take missing there is
 * nothing to export: that is the first one's error.
 */
ExportResult exportSkipping(const std::vector<ExportSource> &sources, const std::vector<const MotionDocument *> &missing,
                            const QString &outDir, const ExportOptions &options, const ExportProgress &progress)
{
    if (sources.empty() && !missing.empty())
        return missingSource(*missing.front());
    if (sources.empty())
        return ExportResult();
    ExportResult result = ClipExporter::exportTakes(sources, outDir, options, progress);
    for (const MotionDocument *doc : missing)
        result.skipped << skippedTake(*doc);
    return result;
}

/** The export source of doc: its own motion, or (a take opened from the feature cache and not shown) a reader of its source. */
ExportSource sourceOf(const MotionDocument &doc)
{
    ExportSource s;
    s.name = doc.name();
    s.cuts = &doc.cutList();
    if (doc.isMotionLoaded()) {
        s.take = &doc.take();
        return s;
    }
    const QString path = doc.source().absolutePath;
    const int animation = doc.source().animation;
    s.load = [path, animation](Take &take, QString *error) {
        LoadError e;
        if (readTake(path, take, e, {}, {}, nullptr, animation))
            return true;
        if (error)
            *error = e.toString();
        return false;
    };
    return s;
}
} // namespace

ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options)
{
    if (doc.sourceState() == SourceState::Missing)
        return missingSource(doc);
    return ClipExporter::exportTakes({sourceOf(doc)}, outDir, options);
}

ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options,
                           const ExportProgress &progress, const std::function<bool(const MotionDocument &)> &includeTake)
{
    std::vector<ExportSource> sources;
    std::vector<const MotionDocument *> missing;
    sources.reserve(static_cast<size_t>(project.takeCount()));
    for (const MotionDocument *doc : project.takes()) {
        if (includeTake && !includeTake(*doc))
            continue;
        if (doc->sourceState() == SourceState::Missing)
            missing.push_back(doc);
        else
            sources.push_back(sourceOf(*doc));
    }
    return exportSkipping(sources, missing, outDir, options, progress);
}

ExportResult exportLibraryClips(const Project &project, const std::vector<LibraryClip> &selection, const QString &outDir,
                                const ExportOptions &options, const ExportProgress &progress)
{
    std::map<int, std::set<int>> wanted; // take → its selected clips, in take order
    for (const LibraryClip &c : selection)
        if (c.take >= 0 && c.take < project.takeCount() && c.clip >= 0 && c.clip < project.take(c.take)->clipCount())
            wanted[c.take].insert(c.clip);
    // Each take's cut list with only the selected clips left for export: the exporter's own
    // rule (skip excluded clips) then writes the selection with the take's numbering.
    std::deque<CutList> marked;
    std::vector<ExportSource> sources;
    std::vector<const MotionDocument *> missing;
    for (const auto &[take, clips] : wanted) {
        const MotionDocument &doc = *project.take(take);
        if (doc.sourceState() == SourceState::Missing) {
            missing.push_back(&doc);
            continue;
        }
        CutList cuts = doc.cutList();
        for (int i = 0; i < cuts.clipCount(); ++i)
            cuts.setClipExcluded(i, clips.count(i) == 0);
        marked.push_back(std::move(cuts));
        ExportSource s = sourceOf(doc);
        s.cuts = &marked.back();
        sources.push_back(std::move(s));
    }
    ExportOptions selected = options;
    selected.includeExcluded = false;
    return exportSkipping(sources, missing, outDir, selected, progress);
}

} // namespace mocapcut
