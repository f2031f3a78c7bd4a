// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "clipexporter.h"

#include <QString>
#include <optional>
#include <vector>

namespace mocapcut {

/**
 * One format clips are exported in. The export dialog, the saved preference, the CLI's
 * --format, the file suffix and the manifest's "format" all read this list.
 */
struct ExportFormatInfo {
    ExportFormat format = ExportFormat::Bvh;
    QString id;                     ///< "bvh", "glb", "fbx": --format, the preference, the file suffix, the manifest
    QString dialogName;             ///< translated, with the suffix: "BVH (.bvh)"
    bool severalAnimations = false; ///< a file may gather a take's clips as named animations (one file per take)
};

/** Every export format, in the order the export dialog lists them (BVH, the default, first). */
std::vector<ExportFormatInfo> exportFormats();

ExportFormatInfo exportFormatInfo(ExportFormat format);

/** The format with this id (exact, lower case), if there is one; "gltf" is the binary glTF export too. */
std::optional<ExportFormat> exportFormatById(const QString &id);

/** The ids for help and error texts: "bvh, glb, fbx". */
QString exportFormatIds();

} // namespace mocapcut
