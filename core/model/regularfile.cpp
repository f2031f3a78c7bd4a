// SPDX-License-Identifier: GPL-3.0-or-later
#include "regularfile.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

bool isRegularFile(const QString &path)
{
    // QFileInfo::isFile() is true only for S_ISREG after following links: devices, FIFOs and
    // sockets are "sequential", directories are directories.
    const QFileInfo info(path);
    return info.exists() && info.isFile();
}

QString notRegularFileReason(const QString &path)
{
    if (isRegularFile(path))
        return QString();
    const QFileInfo info(path);
    const QString name = info.fileName().isEmpty() ? path : info.fileName();
    if (!info.exists())
        return QCoreApplication::translate("RegularFile", "%1 does not exist").arg(name);
    if (info.isDir())
        return QCoreApplication::translate("RegularFile", "%1 is a folder, not a file").arg(name);
    return QCoreApplication::translate("RegularFile", "%1 is not a regular file (a device, a pipe or a socket)").arg(name);
}

} // namespace mocapcut
