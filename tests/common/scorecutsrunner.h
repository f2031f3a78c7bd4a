// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the reference scorer tests/tools/score_cuts.py (a verbatim copy of
// ../shared/tools/score_cuts.py) so tests can compare MocapCut's matching with it.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QStringList>

namespace mocapcut::testing {

inline QString scoreCutsScript()
{
    return QStringLiteral(MOCAPCUT_SOURCE_DIR "/tests/tools/score_cuts.py");
}

/** Runs score_cuts.py with args and --json; returns the parsed output (empty object and *why on failure). */
inline QJsonObject runScoreCuts(const QStringList &args, QString *why)
{
    // The system interpreter first: version-manager shims on PATH can take a second to start.
    QString python = QStandardPaths::findExecutable(QStringLiteral("python3"), {QStringLiteral("/usr/bin"), QStringLiteral("/bin")});
    if (python.isEmpty())
        python = QStandardPaths::findExecutable(QStringLiteral("python3"));
    if (python.isEmpty()) {
        *why = QStringLiteral("python3 not found");
        return {};
    }
    QProcess p;
    p.start(python, QStringList{scoreCutsScript()} + args + QStringList{QStringLiteral("--json")});
    if (!p.waitForFinished(30000) || p.exitCode() != 0) {
        *why = QString::fromUtf8(p.readAllStandardError());
        return {};
    }
    return QJsonDocument::fromJson(p.readAllStandardOutput()).object();
}

} // namespace mocapcut::testing
