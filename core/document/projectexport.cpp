#include "projectexport.h"

#include "project.h"

#include "io/takereader.h"

#include <QCoreApplication>

namespace mocapcut {

namespace {
ExportResult missingSource(const MotionDocument &doc)
{
    ExportResult r;
    r.error = QCoreApplication::translate("ClipExporter", "The source of %1 is missing: %2").arg(doc.name(), doc.source().stateMessage);
    return r;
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
                           const ExportProgress &progress)
{
    std::vector<ExportSource> sources;
    sources.reserve(static_cast<size_t>(project.takeCount()));
    for (const MotionDocument *doc : project.takes()) {
        if (doc->sourceState() == SourceState::Missing)
            return missingSource(*doc);
        sources.push_back(sourceOf(*doc));
    }
    return ClipExporter::exportTakes(sources, outDir, options, progress);
}

} // namespace mocapcut
