// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "takedata.h"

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
    /** Translated: what the reader had to drop to open the file (a loop outside its clip). */
    QStringList notes;
};

/**
 * Size and modification time of a file when it was last read or written; saving over
 * a project file whose stamp changed since is refused, so nobody's work is silently
 * overwritten. size < 0 = not known.
 */
struct FileStamp {
    qint64 size = -1;
    qint64 modifiedMs = -1;
    bool operator==(const FileStamp &o) const { return size == o.size && modifiedMs == o.modifiedMs; }
};

} // namespace mocapcut
