// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/projectdata.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

namespace mocapcut {

/**
 * What a project file holds, as the writer sees it: the takes (by pointer, so a save
 * never copies their motion) and the remembered label vocabulary.
 */
struct ProjectContent {
    std::vector<const TakeData *> takes;
    QStringList extraLabels;
};

/** Writes project files (current format version, see projectformat.h). */
class ProjectWriter {
public:
    /**
     * The JSON of a project as it would be saved at projectPath (relative source
     * paths are computed against its folder).
     */
    static QJsonObject toJson(const ProjectContent &content, const QString &projectPath);
    static QJsonObject takeToJson(const TakeData &take, const QString &projectDir);

    /**
     * Saves through QSaveFile: the old file stays intact until commit() succeeds.
     * Marks nothing clean (the document does that when this returned true). Refuses
     * to overwrite a project file of a newer format version. On failure *error names
     * the path and the reason.
     */
    static bool writeFile(const ProjectContent &content, const QString &path, QString *error);
};

/**
 * The stamp of the file at path now (size, modification time), or an empty stamp when
 * it does not exist. Recorded after a load and after a save.
 */
FileStamp fileStampOf(const QString &path);

} // namespace mocapcut
