// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "motion.h"
#include "skeleton.h"

#include <QString>
#include <QStringList>

namespace mocapcut {

/** Which way is up in the file's own axes (FK results stay in file axes; views rotate). */
enum class UpAxis { Y, Z };

/** A loaded take: hierarchy + motion + what the reader had to say about it. */
struct Take {
    Skeleton skeleton;
    Motion motion;
    QString sourcePath;        ///< absolute path it was read from
    QString formatName;        ///< "BVH" or "ASF/AMC"
    QStringList warnings;      ///< translated, non-fatal ("Frames: says 100 but 98 rows follow; using 98")
    UpAxis upAxis = UpAxis::Y; ///< guessed from the rest pose by the reader
};

} // namespace mocapcut
