// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {
struct LoadedProject;
class MotionDocument;
class Project;
class ProjectLock;
} // namespace mocapcut

namespace mocapcut::cli {

/** Whether a verb's input names a project (.mocapcut or .json) rather than a take file. */
bool isProjectFile(const QString &path);

/**
 * Reads the project file into project (its takes with their cuts, labels and loops), printing
 * its warnings on stderr. Returns ExitOk, or prints the file's problem and returns ExitBadInput.
 */
int loadProjectFile(const QString &path, Project &project);

/**
 * Prints a project's load warnings on stderr ("warning: ..."), then, when takes have no source
 * file, once what to do about it.
 */
void printLoadWarnings(const LoadedProject &loaded);

/**
 * The error of a verb that needs the motion of a take whose source is missing: short, since
 * the load warning above has already named the file and what to do.
 */
QString missingSourceError(const MotionDocument &take);

/**
 * Whether take number index (0-based) of a project is the one --take names: its name, its
 * file name or path, or its 1-based index. Every verb with --take matches the same way.
 */
bool takeMatches(const MotionDocument &take, int index, const QString &want);

/** The index of the first take --take names, or -1. */
int findTake(const Project &project, const QString &want);

/**
 * Takes the editor's lock of a project a verb is about to write; it is held until lock is
 * destroyed. Returns ExitOk, or prints who holds the project open and returns ExitBadInput
 * before anything is written. A folder where no lock file can be made is written unlocked,
 * as the editor opens it.
 */
int lockForWriting(ProjectLock &lock);

} // namespace mocapcut::cli
