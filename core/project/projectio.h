// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/projectwriter.h"
#include "model/loaderror.h"
#include "model/projectdata.h"
#include "model/takedata.h"
#include "document/takesource.h"

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

namespace mocapcut {

class Project;

/*
 * The project half of loading; takesource.h reads a single take. The same factory rules hold:
 * plain values, no QObject, so loadProject() runs on a worker thread.
 */

/** A project file with every take loaded (or marked missing). */
struct LoadedProject {
    QString path;                 ///< absolute path of the project file
    ProjectData data;             ///< takes[i] are complete TakeData values
    QStringList warnings;         ///< translated: missing / changed sources, dropped cuts
};

/**
 * Reads the project file and each take's source (relative path first, then
 * the absolute one). A source that cannot be read leaves its take Missing with
 * its cuts; a changed one is loaded and marked Changed. Fails only when the
 * project file itself is unreadable, or on cancel.
 */
bool loadProject(const QString &path, LoadedProject &out, LoadError &error, const ProgressCallback &progress = {});

/**
 * Replaces project's contents with a loaded project (call on project's thread).
 * With markClean the result is unmodified (a freshly opened file, migrated or
 * not); otherwise it is marked modified (a restored recovery).
 */
void applyLoadedProject(Project &project, LoadedProject loaded, bool markClean = true);

/**
 * Saves project to path through ProjectWriter and, only when the file was committed,
 * marks every take clean and sets the project's path and file stamp. On failure the
 * project stays modified. Refuses to overwrite a file another program changed since
 * this session read or wrote it, unless overwriteChanged (Save As, a confirmed overwrite).
 */
bool saveProject(Project &project, const QString &path, QString *error, bool overwriteChanged = false);

/** What ProjectWriter writes for project (the takes by pointer: nothing is copied). */
ProjectContent projectContent(const Project &project);

/**
 * The warning for a take whose source file is not there: "PATH was not found; its cuts are
 * kept." What to do about it is the front end's to say (the editor's Locate Source File, the
 * command line's own advice), once for all the missing takes.
 */
QString missingSourceMessage(const QString &absolutePath);

/** How many of the takes have no source file (SourceState::Missing). */
int missingSourceCount(const std::vector<TakeData> &takes);

/** Translated one-line status of a take's source for the takes dock and `project show`. */
QString describeSourceState(const SourceInfo &source);

} // namespace mocapcut
