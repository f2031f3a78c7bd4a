// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one way the tests read a whole file.
#include <QByteArray>
#include <QFile>
#include <QString>

namespace mocapcut::testing {

/** The bytes of the file at path, empty when it cannot be read: to compare outputs, or check a file was left unchanged. */
inline QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace mocapcut::testing
