// SPDX-License-Identifier: GPL-3.0-or-later
#include "filestamp.h"

#include <QFile>
#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace mocapcut {

bool regularFileStamp(const QString &path, FileStamp &out)
{
#ifdef Q_OS_UNIX
    struct stat st;
    if (path.isEmpty() || ::stat(QFile::encodeName(path).constData(), &st) != 0 || !S_ISREG(st.st_mode))
        return false;
    out.size = static_cast<qint64>(st.st_size);
    out.modifiedMs = static_cast<qint64>(st.st_mtim.tv_sec) * 1000 + st.st_mtim.tv_nsec / 1000000;
    return true;
#else
    const QFileInfo info(path);
    if (!info.isFile())
        return false;
    out.size = info.size();
    out.modifiedMs = info.lastModified().toMSecsSinceEpoch();
    return true;
#endif
}

} // namespace mocapcut
