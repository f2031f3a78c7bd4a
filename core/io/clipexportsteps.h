// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "animationclip.h"
#include "clipexporter.h"

#include <QDir>
#include <QHash>
#include <QList>
#include <QSet>
#include <QString>
#include <QStringList>

#include <vector>

/**
 * The steps of an export (ClipExporter), in the order it runs them: planning the file names,
 * finding the files it would replace, reading a take that is not in memory, writing a take's
 * clips, merging the manifest. Each step is a function of values, so each can be tested alone.
 */
namespace mocapcut::clipexport {

/** One clip to write. */
struct Job {
    int source;         ///< index into the sources
    QString takeName;
    int clipIndex;      ///< 1-based
    QString label;
    int first;
    int last;
    bool loop = false;  ///< [first, last] is the clip's loop range
};

/** What the files of a format hold. */
struct FileLayout {
    QString suffix;          ///< "bvh", "glb" or "fbx"
    bool fbx = false;
    bool animations = false; ///< glTF and FBX hold named animations; BVH holds one motion
    bool onePerTake = false; ///< one file per take gathers the take's clips as its animations
};

FileLayout fileLayout(const ExportOptions &options);

/** The file names an export writes, decided before anything is written. */
struct FilePlan {
    QStringList names;              ///< per job
    QHash<int, QString> takeFiles;  ///< one file per take: its name, by source
    QSet<QString> used;             ///< the names, lower case (names differing in case collide on some systems)
};

/**
 * Planning: every file name from the template and the frame counts alone (a take not in memory
 * is read only when its turn comes), colliding names numbered "_2", "_3", ... The translated
 * error when a job's take has no motion or its frames are not inside the take; empty on success.
 */
QString planFiles(const std::vector<ExportSource> &sources, const QList<Job> &jobs, const ExportOptions &options,
                  const FileLayout &layout, FilePlan &plan);

/**
 * Conflicts: the files of the plan that already exist in dir, each once, after "manifest.json"
 * when the folder's manifest is not a MocapCut one (manifestReadable false).
 */
QStringList conflictsOf(const QDir &dir, const FilePlan &plan, bool manifestReadable);

/** The translated refusal of an export that would replace these files. */
QString conflictMessage(const QDir &dir, const QStringList &conflicts);

/**
 * Lazy loading: source's take, read into loaded when it is not in memory (the previous take's
 * motion is dropped first). nullptr with the translated error when it cannot be read or has no motion.
 */
const Take *takeOf(const ExportSource &source, Take &loaded, QString &error);

/**
 * Writing: the clips of one take, jobs [begin, end) (named by plan.names), appended to written
 * as manifest entries. The translated error of the first clip or file that cannot be written.
 */
QString writeTakeClips(const Take &take, const QList<Job> &jobs, qsizetype begin, qsizetype end, const FilePlan &plan,
                       const QDir &dir, const ExportOptions &options, const FileLayout &layout, QList<ExportedClip> &written);

/**
 * The manifest: the entries of earlier exports (kept) whose file this export did not rewrite
 * and that still exists in dir, then this export's entries.
 */
QList<ExportedClip> mergedManifest(const QList<ExportedClip> &kept, const QList<ExportedClip> &written,
                                   const QSet<QString> &rewritten, const QDir &dir);

} // namespace mocapcut::clipexport
