#pragma once

#include "io/clipexporter.h"

namespace mocapcut {

class MotionDocument;
class Project;

/** Every clip of one take (not excluded unless options say so); a missing source is an error. */
ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options = {});

/**
 * All takes of a project into one folder, one manifest; a missing source is an error (and
 * nothing is written). A take opened from the feature cache and not shown is read from its
 * source when its turn comes and dropped after its clips are written: the export holds the
 * motion of one such take at a time however large the library. progress hears of every take
 * written and may stop the export (ExportResult::cancelled).
 */
ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options = {},
                           const ExportProgress &progress = {});

} // namespace mocapcut
