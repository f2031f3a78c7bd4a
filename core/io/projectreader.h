// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/projectdata.h"

#include <QByteArray>
#include <QString>

namespace mocapcut {

/**
 * Parses project files. Never throws; every problem is reported with the file,
 * line/column when the JSON itself is broken, and a translated message naming
 * the offending field ("takes[0].cuts[3].frame: frame 900 is outside the take
 * (0 ... 899)"). A newer formatVersion is refused without touching the file.
 */
class ProjectReader {
public:
    static bool readFile(const QString &path, ProjectData &out, LoadError &error);
    /**
     * projectDir resolves relative source paths to absolute ones (when the
     * recorded absolute path is empty); displayName is used in errors.
     */
    static bool readData(const QByteArray &data, const QString &displayName, const QString &projectDir,
                         ProjectData &out, LoadError &error);
    /**
     * readData() through QJsonDocument alone. readData() and readFile() read a file of the
     * current format version with a FlatJsonTree per take instead (no tree of the whole file)
     * and fall back to this for anything else; both give the same result, which the tests
     * check on mutated files.
     */
    static bool readDataWithQJsonDocument(const QByteArray &data, const QString &displayName, const QString &projectDir,
                                          ProjectData &out, LoadError &error);
    /** formatVersion of a project file, 0 when it is not one (used to refuse overwriting newer files). */
    static int peekVersion(const QString &path);
};

} // namespace mocapcut
