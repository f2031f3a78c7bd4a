// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one way the tests read and replace a whole file.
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

/** Replaces the file at path with bytes (a truncated, damaged or foreign file where a test wants one); false when it cannot. */
inline bool writeFileBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

} // namespace mocapcut::testing
