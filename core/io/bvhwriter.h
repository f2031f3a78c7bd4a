// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/motion.h"
#include "model/skeleton.h"

#include <QIODevice>
#include <QString>

namespace mocapcut {

/**
 * Writes a Skeleton and frames of a Motion as BVH that Blender, three.js and
 * BvhReader import: the same hierarchy (several roots included), channel names
 * and order, End Sites (with their name when the file had one), tab
 * indentation, LF line endings, right "Frames:" and "Frame Time:". Numbers are
 * written locale-independently in the shortest form that reads back to the same
 * float (offsets and frame time: the same double), so reading the output gives
 * back exactly the input.
 *
 * Frames are 0-based rows of the Motion; [firstFrame, lastFrame] is inclusive.
 * For a Motion without frames pass 0 and -1. Rows are formatted into a reused
 * buffer with std::to_chars, so exporting clips of long takes is fast.
 */
class BvhWriter {
public:
    /** Writes to an open device; on failure returns false and sets *error (translated) if given. */
    static bool write(QIODevice &device, const Skeleton &skeleton, const Motion &motion, int firstFrame,
                      int lastFrame, QString *error = nullptr);
    /** Writes all frames. */
    static bool write(QIODevice &device, const Skeleton &skeleton, const Motion &motion, QString *error = nullptr)
    {
        return write(device, skeleton, motion, 0, motion.frameCount() - 1, error);
    }
    /** Writes through QSaveFile: the file is replaced only when everything was written. */
    static bool writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion, int firstFrame,
                          int lastFrame, QString *error = nullptr);
    static bool writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion, QString *error = nullptr)
    {
        return writeFile(path, skeleton, motion, 0, motion.frameCount() - 1, error);
    }
};

} // namespace mocapcut
