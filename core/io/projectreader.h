#pragma once

#include "document/takedata.h"
#include "loaderror.h"

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <vector>

namespace mocapcut {

/**
 * A project file as read, before any take is loaded: per take the recorded
 * source, parameters, bone-map override and cuts (TakeData with an empty Take;
 * cuts use the recorded frame count).
 */
struct ProjectData {
    int formatVersion = 0;        ///< version found in the file (before migration)
    QString generator;
    std::vector<TakeData> takes;
    QStringList extraLabels;      ///< remembered label vocabulary
};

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
    /** formatVersion of a project file, 0 when it is not one (used to refuse overwriting newer files). */
    static int peekVersion(const QString &path);
};

} // namespace mocapcut
