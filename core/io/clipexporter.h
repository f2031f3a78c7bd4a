// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/take.h"

#include <QList>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace mocapcut {

/** The file format of exported clips. */
enum class ExportFormat { Bvh, Glb, Fbx };

/** How clips are written. */
struct ExportOptions {
    /**
     * File name (without ".bvh", ".glb" or ".fbx") from placeholders: {take}, {index} (1-based),
     * {index:NN} (zero-padded to NN digits), {label}, {start}, {end}, {frames}.
     * Characters unsafe in file names are replaced by '_'; an empty label leaves no
     * dangling separator; names that would collide get "_2", "_3", ...
     */
    QString nameTemplate = QStringLiteral("{take}_{index:02}_{label}");
    bool includeExcluded = false;   ///< also write clips flagged "exclude from export"
    bool writeManifest = true;      ///< manifest.json and manifest.csv in the output folder
    ExportFormat format = ExportFormat::Bvh;
    /**
     * glTF and FBX: one file per take ("{take}.glb", "{take}.fbx") holding every clip as its
     * own animation (FBX: animation stack) named after its label, the layout engines list as
     * a take's animations. BVH ignores it.
     */
    bool oneFilePerTake = false;
    /**
     * Replace clip files that already exist in the output folder. When false (the default) an
     * export that would replace a file writes nothing and lists the files in
     * ExportResult::conflicts, so the caller can ask (GUI) or refuse (CLI without --overwrite).
     */
    bool overwrite = false;
    /**
     * Frames of seam blend on clips that have a loop range (0 = off): the loop's last frames
     * are eased into the frames that lead into its first one (loopWithSeamBlend()), so the
     * file plays seamlessly on repeat. Clips without a loop are written as they are.
     */
    int seamBlendFrames = 0;
};

/** One written clip, as listed in the manifest. */
struct ExportedClip {
    QString take;
    int clipIndex = 0;      ///< 1-based, as shown in the clip list
    QString label;
    int start = 0;          ///< first frame in the source take (0-based, inclusive)
    int end = 0;            ///< last frame (inclusive)
    int frames = 0;
    double seconds = 0.0;
    QString file;           ///< file name inside the output folder
    QString animation;      ///< glTF, FBX: the name of the clip's animation (FBX: animation stack) in file
    QString format = QStringLiteral("bvh"); ///< "bvh", "glb" or "fbx"
    bool loop = false;      ///< start/end are the clip's loop range, not the whole clip
    int seamBlendFrames = 0;///< frames of seam blend written (loops only)
};

struct ExportResult {
    QString error;                 ///< translated, names the file; empty on success
    QList<ExportedClip> clips;     ///< what was written (also on partial failure)
    QString manifestJson;          ///< absolute paths of the manifests, when written
    QString manifestCsv;
    /** Files in the output folder the export would have replaced (only when options.overwrite is off). */
    QStringList conflicts;
    /** The progress callback stopped the export: clips (and the manifest) hold what was written until then. */
    bool cancelled = false;
    /**
     * Translated, one per take of a project or selection left out because its source file is
     * missing ("walk_03 (/takes/walk_03.bvh)"): the other takes were exported.
     */
    QStringList skipped;

    bool ok() const { return error.isEmpty(); }
};

/**
 * A take to export: its motion, name and cuts (not owned), or, for a take whose motion is
 * not in memory (opened from the feature cache and not shown), how to read it: take null
 * and load set. Such a take is read when its turn comes and dropped after its clips.
 */
struct ExportSource {
    const Take *take = nullptr;
    QString name;
    const CutList *cuts = nullptr;
    /** Reads the take; false with a translated *error. */
    std::function<bool(Take &take, QString *error)> load;
};

/** Takes exported so far, of total (after each take); returning false stops the export. */
using ExportProgress = std::function<bool(int done, int total)>;

/**
 * Writes clips as separate BVH files through BvhWriter (same hierarchy, the
 * clip's frames, right Frames:/Frame Time:), as glTF through GltfWriter or as FBX
 * through FbxWriter (a file per clip, or per take with a named animation per clip;
 * FBX names are the labels with the characters file names reject replaced), plus a
 * manifest in JSON and CSV (take, clip index, label, start, end, frames, seconds, file;
 * the JSON also names each clip's format and, for glTF and FBX, its animation).
 *
 * The manifest is merged: manifest.json / manifest.csv describe every clip file in the folder,
 * so exporting a second take into the same folder keeps the first take's entries. An entry is
 * replaced only when its file is written again; entries whose file was deleted are dropped. A
 * manifest.json that is not a MocapCut manifest counts as a conflict (see ExportOptions::overwrite).
 *
 * A clip with a loop range inside it (Clip::hasLoop()) is written as that range; its manifest
 * entry says "loop": true and how many frames of seam blend it got ("seamBlendFrames").
 */
class ClipExporter {
public:
    /** Every clip of cuts (not excluded unless options say so). */
    static ExportResult exportTake(const Take &take, const QString &takeName, const CutList &cuts,
                                   const QString &outDir, const ExportOptions &options = {});
    /**
     * Several takes into one folder, one manifest (a project's export), take by take: a take
     * to be read is read, written and dropped before the next. When progress says stop, or a
     * take cannot be read or written, the manifest lists what was written until then.
     */
    static ExportResult exportTakes(const std::vector<ExportSource> &takes, const QString &outDir,
                                    const ExportOptions &options = {}, const ExportProgress &progress = {});
    /** Just frames [first, last] (e.g. a picked clip), with its own manifest entry. */
    static ExportResult exportRange(const Take &take, const QString &takeName, int first, int last, const QString &label,
                                    const QString &outDir, const ExportOptions &options = {});
    /**
     * One clip, numbered as in its take (Clip::index + 1, as exportTake() numbers it; 1 for a clip
     * without an index): its loop range when it has one inside it (Clip::hasLoop()), else the whole clip.
     */
    static ExportResult exportClip(const Take &take, const QString &takeName, const Clip &clip, const QString &outDir,
                                   const ExportOptions &options = {});

    /** The file name (with ".bvh" or the given suffix) for a clip; see ExportOptions::nameTemplate. */
    static QString fileName(const QString &nameTemplate, const QString &takeName, int clipIndex, const QString &label,
                            int start, int end, const QString &suffix = QStringLiteral("bvh"));
    /** Replaces characters that are unsafe in file names on any platform. */
    static QString sanitize(const QString &name);
    /** Writes manifest.json and manifest.csv for clips into outDir (replacing them; see the class note on merging). */
    static bool writeManifest(const QList<ExportedClip> &clips, const QString &outDir, ExportResult &result);
    /**
     * The entries of the MocapCut manifest.json in outDir. False when the file exists but is not a
     * MocapCut manifest; true with no entries when there is none.
     */
    static bool readManifest(const QString &outDir, QList<ExportedClip> &clips);
};

} // namespace mocapcut
