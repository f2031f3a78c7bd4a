#include "projectexport.h"

#include "project.h"

#include <QCoreApplication>

namespace mocapcut {

namespace {
ExportResult missingSource(const MotionDocument &doc)
{
    ExportResult r;
    r.error = QCoreApplication::translate("ClipExporter", "The source of %1 is missing: %2").arg(doc.name(), doc.source().stateMessage);
    return r;
}
}

ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options)
{
    if (doc.sourceState() == SourceState::Missing)
        return missingSource(doc);
    return ClipExporter::exportTake(doc.take(), doc.name(), doc.cutList(), outDir, options);
}

ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options)
{
    std::vector<ExportSource> sources;
    for (const MotionDocument *doc : project.takes()) {
        if (doc->sourceState() == SourceState::Missing)
            return missingSource(*doc);
        sources.push_back(ExportSource{&doc->take(), doc->name(), &doc->cutList()});
    }
    return ClipExporter::exportTakes(sources, outDir, options);
}

} // namespace mocapcut
