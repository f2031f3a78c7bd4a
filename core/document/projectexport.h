#pragma once

#include "io/clipexporter.h"

namespace mocapcut {

class MotionDocument;
class Project;

/** Every clip of one take (not excluded unless options say so); a missing source is an error. */
ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options = {});

/** All takes of a project into one folder, one manifest; a missing source is an error. */
ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options = {});

} // namespace mocapcut
