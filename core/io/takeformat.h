// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "takereader.h"

#include <QString>
#include <QStringList>
#include <vector>

namespace mocapcut {

/** What readTake() passes on to a format's reader besides the path. */
struct TakeReadRequest {
    ProgressCallback progress;
    ReadLimits limits;
    QByteArray *sha256Hex = nullptr; ///< when set: the hex SHA-256 of the file readTake() documents
    int animation = 0;               ///< which of the file's animations (see takeAnimations())
};

/**
 * A file format MocapCut reads takes from. A format describes itself: readTake(), the editor's
 * open and add dialogs, the drop targets and the CLI's help all read the registry, so adding a
 * format is one subclass plus one line in TakeFormat::all().
 */
class TakeFormat {
public:
    virtual ~TakeFormat() = default;
    /** Translated name for file dialogs ("BVH files"). */
    virtual QString dialogName() const = 0;
    /** Short untranslated name for lists of formats ("BVH", "ASF/AMC"). */
    virtual QString shortName() const = 0;
    /** The file extensions it reads, lower case, without the dot, the usual one first. */
    virtual QStringList suffixes() const = 0;
    /** True when one file may hold several animations (one take each). */
    virtual bool hasSeveralAnimations() const = 0;
    /** Reads one animation of the file. Never throws; false with error filled on failure. */
    virtual bool read(const QString &path, Take &out, LoadError &error, const TakeReadRequest &request) const = 0;
    /** The names of the file's animations in file order; the default is one unnamed animation. */
    virtual bool animationNames(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits) const;

    /** The registered formats, in the order dialogs list them. */
    static const std::vector<const TakeFormat *> &all();
    /** The format reading files of this extension (any case, without the dot), or nullptr. */
    static const TakeFormat *forSuffix(const QString &suffix);
    /** The format reading this file, by its extension, or nullptr. */
    static const TakeFormat *forPath(const QString &path);
};

/** Every extension a take may have, lower case, without the dot, in registry order. */
QStringList takeSuffixes();

/**
 * Every take file below a folder (any registered extension, any case), recursively, sorted by
 * path so the order is reproducible: what giving a folder to `detect`, `project add` or the
 * editor opens.
 */
QStringList takeFilesBelow(const QString &folder);

/** The extensions as the help texts list them: ".bvh, .amc, .fbx, .gltf, .glb, .dae". */
QString takeSuffixList();

/** The short names of the formats: "BVH, ASF/AMC, FBX, glTF/GLB, Collada". */
QString takeFormatNames();

/**
 * The name filter of the open and add dialogs: all takes first, then one entry per format
 * ("Motion capture takes (*.bvh *.amc ...);;BVH files (*.bvh);;...").
 */
QString takeNameFilter();

} // namespace mocapcut
