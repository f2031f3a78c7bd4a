// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/clipexporter.h"

#include <functional>
#include <vector>

namespace mocapcut {

class MotionDocument;
class Project;
struct LibraryClip;

/** Every clip of one take (not excluded unless options say so); a missing source is an error. */
ExportResult exportDocument(const MotionDocument &doc, const QString &outDir, const ExportOptions &options = {});

/**
 * All takes of a project into one folder, one manifest; a take whose source is missing is
 * left out and named in ExportResult::skipped (every take missing: an error, nothing written). A take opened from the feature cache and not shown is read from its
 * source when its turn comes and dropped after its clips are written: the export holds the
 * motion of one such take at a time however large the library. progress hears of every take
 * written and may stop the export (ExportResult::cancelled). includeTake, when given, picks the
 * takes to export (the editor's "curated takes only").
 */
ExportResult exportProject(const Project &project, const QString &outDir, const ExportOptions &options = {},
                           const ExportProgress &progress = {}, const std::function<bool(const MotionDocument &)> &includeTake = {});

/**
 * Just the clips of a selection (as findLibraryClips() gives them: take and clip index) into
 * one folder, one manifest, through the project's export: each clip keeps its number in its
 * take ({index}), a loop clip is written as its loop, and a selected clip marked "exclude from
 * export" is written too (it was asked for by name). The takes of the selection are read one
 * at a time; a take whose source is missing is left out and named in ExportResult::skipped (as
 * for exportProject()). An empty selection writes nothing.
 */
ExportResult exportLibraryClips(const Project &project, const std::vector<LibraryClip> &selection, const QString &outDir,
                                const ExportOptions &options = {}, const ExportProgress &progress = {});

} // namespace mocapcut
