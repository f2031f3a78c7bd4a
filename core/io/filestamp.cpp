// SPDX-License-Identifier: GPL-3.0-or-later
#include "filestamp.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace mocapcut {

namespace {
constexpr qint64 kNsPerMs = 1000000;
} // namespace

bool regularFileIdentity(const QString &path, FileIdentity &out)
{
#ifdef Q_OS_UNIX
    struct stat st;
    if (path.isEmpty() || ::stat(QFile::encodeName(path).constData(), &st) != 0 || !S_ISREG(st.st_mode))
        return false;
    out.size = static_cast<qint64>(st.st_size);
    out.modifiedNs = static_cast<qint64>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    out.device = static_cast<quint64>(st.st_dev);
    out.inode = static_cast<quint64>(st.st_ino);
    return true;
#else
    const QFileInfo info(path);
    if (!info.isFile())
        return false;
    out.size = info.size();
    out.modifiedNs = info.lastModified().toMSecsSinceEpoch() * kNsPerMs;
    out.device = 0;
    out.inode = 0;
    return true;
#endif
}

bool regularFileStamp(const QString &path, FileStamp &out)
{
    FileIdentity identity;
    if (!regularFileIdentity(path, identity))
        return false;
    out.size = identity.size;
    // Rounded down, as the seconds and the nanoseconds within them count: a time before
    // 1970 has negative seconds but a positive nanosecond part.
    out.modifiedMs = identity.modifiedNs / kNsPerMs - (identity.modifiedNs % kNsPerMs < 0 ? 1 : 0);
    return true;
}

} // namespace mocapcut
