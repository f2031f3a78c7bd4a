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
    const QString name = QFileInfo(path).fileName().isEmpty() ? path : QFileInfo(path).fileName();
    return QCoreApplication::translate("RegularFile", "%1 does not exist or is not a file").arg(name);
}

} // namespace mocapcut
