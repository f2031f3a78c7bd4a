// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * The check every reader makes before it opens a path: the path must name a regular file
 * (a symbolic link to one is fine). A character device such as /dev/zero would be read
 * forever, a FIFO blocks open() until a writer appears, and a directory or socket cannot be
 * read at all, so they are refused before a byte is read.
 *
 * Returns the translated reason ("take.bvh does not exist", "take.bvh is a folder, not a
 * file", "take.bvh is not a regular file (a device, a pipe or a socket)"), or an empty string
 * when the path may be opened.
 */
QString notRegularFileReason(const QString &path);

/** True when path names a regular file (symbolic links followed). */
bool isRegularFile(const QString &path);

} // namespace mocapcut
