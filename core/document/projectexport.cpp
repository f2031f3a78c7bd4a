#include "projectexport.h"

#include "project.h"

#include "io/takereader.h"

#include <QCoreApplication>

#include <deque>

namespace mocapcut {

namespace {
ExportResult missingSource(const MotionDocument &doc)
{
    ExportResult r;
    r.error = QCoreApplication::translate("ClipExporter", "The source of %1 is missing: %2").arg(doc.name(), doc.source().stateMessage);
    return r;
}

/**
 * The take of doc with its motion: its own, or (a take opened from the feature cache and not
 * shown) read from its source into storage. False with out.error.
 */
bool takeWithMotion(const MotionDocument &doc, std::deque<Take> &storage, const Take *&take, ExportResult &out)
{
    take = &doc.take();
    if (doc.isMotionLoaded())
        return true;
    storage.emplace_back();
    LoadError e;
    if (!readTake(doc.source().absolutePath, storage.back(), e, {}, {}, nullptr, doc.source().animation)) {
        out.error = e.toString();
        return false;
    }
    take = &storage.back();
    return true;
}
} // namespace

ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options)
{
    if (doc.sourceState() == SourceState::Missing)
        return missingSource(doc);
    std::deque<Take> storage;
    const Take *take = nullptr;
    ExportResult failed;
    if (!takeWithMotion(doc, storage, take, failed))
        return failed;
    return ClipExporter::exportTake(*take, doc.name(), doc.cutList(), outDir, options);
}

ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options)
{
    std::vector<ExportSource> sources;
    std::deque<Take> storage; // stable addresses for the ExportSources
    for (const MotionDocument *doc : project.takes()) {
        if (doc->sourceState() == SourceState::Missing)
            return missingSource(*doc);
        const Take *take = nullptr;
        ExportResult failed;
        if (!takeWithMotion(*doc, storage, take, failed))
            return failed;
        sources.push_back(ExportSource{take, doc->name(), &doc->cutList()});
    }
    return ClipExporter::exportTakes(sources, outDir, options);
}

} // namespace mocapcut
