// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QString>
#include <functional>

namespace mocapcut {

/**
 * Why a file could not be read: where (file, 1-based line and column; 0 when
 * not applicable) and a translated message. toString() gives the
 * compiler-style "file:line:col: message" the CLI prints.
 */
struct LoadError {
    QString file;
    int line = 0;
    int column = 0;
    QString message;
    bool cancelled = false;    ///< the progress callback asked to stop; not a user-facing error

    bool isError() const { return !message.isEmpty() || cancelled; }
    QString toString() const
    {
        QString where = file;
        if (line > 0) {
            where += QLatin1Char(':') + QString::number(line);
            if (column > 0)
                where += QLatin1Char(':') + QString::number(column);
        }
        return where + QLatin1String(": ") + message;
    }
};

/**
 * Called by readers from time to time with bytes (or units) done and total.
 * Return false to cancel; the reader then stops and reports cancelled = true.
 * May be empty.
 */
using ProgressCallback = std::function<bool(qint64 done, qint64 total)>;

} // namespace mocapcut
