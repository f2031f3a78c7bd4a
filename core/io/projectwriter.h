#pragma once

#include "document/project.h"

#include <QJsonObject>
#include <QString>

namespace mocapcut {

class MotionDocument;

/** Writes project files (current format version, see projectformat.h). */
class ProjectWriter {
public:
    /**
     * The JSON of a project as it would be saved at projectPath (relative source
     * paths are computed against its folder).
     */
    static QJsonObject toJson(const Project &project, const QString &projectPath);
    static QJsonObject takeToJson(const MotionDocument &doc, const QString &projectDir);

    /**
     * Saves through QSaveFile: the old file stays intact until commit() succeeds.
     * Does NOT mark anything clean (see saveProject()). Refuses to overwrite a
     * project file of a newer format version. On failure *error names the path
     * and the reason.
     */
    static bool writeFile(const Project &project, const QString &path, QString *error);
};

/**
 * Saves project to path and, only when the file was committed, marks every take
 * clean and sets the project's path. On failure the project stays modified.
 */
bool saveProject(Project &project, const QString &path, QString *error, bool overwriteChanged = false);

/**
 * The stamp of the file at path now (size, modification time), or an empty stamp when
 * it does not exist. Recorded after a load and after a save.
 */
Project::DiskStamp diskStampOf(const QString &path);

} // namespace mocapcut
