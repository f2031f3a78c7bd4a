// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/projectdata.h"

#include <QString>
#include <QtGlobal>

namespace mocapcut {

/**
 * A regular file as one stat() sees it: its size, modification time in nanoseconds and,
 * where the system has them, its device and inode. A file rewritten through QSaveFile is a
 * new inode with a new time even when its size and millisecond happen to be the same, so the
 * identity tells a replaced file from the one recorded where a stamp cannot.
 */
struct FileIdentity {
    qint64 size = -1;
    qint64 modifiedNs = -1;
    quint64 device = 0;
    quint64 inode = 0;
    bool operator==(const FileIdentity &o) const
    {
        return size == o.size && modifiedNs == o.modifiedNs && device == o.device && inode == o.inode;
    }
    bool operator!=(const FileIdentity &o) const { return !(*this == o); }
};

/**
 * The identity of the regular file at path, false when there is none. One stat() and no
 * time-zone lookup: QFileInfo::lastModified() converts to local time, which makes glibc look
 * at /etc/localtime twice per call, and opening a library stats every take.
 */
bool regularFileIdentity(const QString &path, FileIdentity &out);

/**
 * Size and modification time of the regular file at path (its identity, in milliseconds),
 * false when there is none. The milliseconds are counted as QFileInfo counts them (whole
 * seconds and the whole milliseconds of the nanoseconds), so stamps recorded through either
 * compare equal.
 */
bool regularFileStamp(const QString &path, FileStamp &out);

} // namespace mocapcut
