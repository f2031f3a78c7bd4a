// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the built mocapcut-cli for end-to-end tests, with English messages whatever
// the machine's locale (the CLI follows LANGUAGE/LC_*/LANG).
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace mocapcut::testing {

struct CliRun {
    int exitCode = -1;  ///< -1 when the process did not finish normally
    QByteArray out;
    QByteArray err;
};

inline CliRun runCli(const QStringList &args)
{
    CliRun r;
#ifdef MOCAPCUT_CLI_PATH
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"LANGUAGE", "LC_ALL", "LC_MESSAGES"})
        env.remove(QLatin1String(name));
    env.insert(QStringLiteral("LANG"), QStringLiteral("C"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(MOCAPCUT_CLI_PATH), args);
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit) {
        qWarning("mocapcut-cli did not finish: %s", qPrintable(p.errorString()));
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
#else
    Q_UNUSED(args);
#endif
    return r;
}

/** `project new PROJECT` then `project add PROJECT TAKES… --no-detect`; false (with the CLI's message) when either fails. */
inline bool makeCliProject(const QString &project, const QStringList &takes)
{
    for (const QStringList &args : {QStringList{QStringLiteral("project"), QStringLiteral("new"), project},
                                    QStringList{QStringLiteral("project"), QStringLiteral("add"), project} + takes + QStringList{QStringLiteral("--no-detect")}}) {
        const CliRun r = runCli(args);
        if (r.exitCode != 0) {
            qWarning("mocapcut-cli %s: %s", qPrintable(args.join(QLatin1Char(' '))), r.err.constData());
            return false;
        }
    }
    return true;
}

} // namespace mocapcut::testing
