// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/projectdata.h"

#include <QString>

namespace mocapcut {

/**
 * Size and modification time of the regular file at path, false when there is none. One
 * stat() and no time-zone lookup: QFileInfo::lastModified() converts to local time, which
 * makes glibc look at /etc/localtime twice per call, and opening a library stats every
 * take. The milliseconds are counted as QFileInfo counts them (whole seconds and the whole
 * milliseconds of the nanoseconds), so stamps recorded through either compare equal.
 */
bool regularFileStamp(const QString &path, FileStamp &out);

} // namespace mocapcut
