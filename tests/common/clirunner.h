// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the built mocapcut-cli for end-to-end tests: every test that starts the CLI goes
// through runCli(), so all of them get the same environment (English messages whatever the
// machine's locale: the CLI follows LANGUAGE/LC_*/LANG), the same time limit and the same
// report of a run that did not finish.
#include "filebytes.h"
#include "timelimits.h"

#include <QByteArray>
#include <QList>
#include <QPair>
#include <QProcess>
#include <QString>
#include <QStringList>

/**
 * Skips the calling test function when this build has no mocapcut-cli (the build system
 * defines MOCAPCUT_CLI_PATH for every test that includes this header).
 */
#ifdef MOCAPCUT_CLI_PATH
#define REQUIRE_CLI() \
    do { \
    } while (false)
#else
#define REQUIRE_CLI() QSKIP("mocapcut-cli is not built")
#endif

namespace mocapcut::testing {

/** How to run the CLI, beyond its arguments. */
struct CliOptions {
    /** Variables set on top of the English environment, e.g. {"LANG", "zh_CN.UTF-8"}. */
    QList<QPair<QString, QString>> env;
    /** Run in this folder (default: the test's). */
    QString workingDirectory;
    /** Written to the CLI's standard input, which is then closed. */
    QByteArray input;
    /** Longer than any CLI test needs; scaled for instrumented builds (timelimits.h). */
    int timeoutMs = int(timeLimitMs(120000));
};

struct CliRun {
    int exitCode = -1;  ///< -1 when the process did not finish normally (did not start, crashed, timed out)
    QByteArray out;
    QByteArray err;
    QString failure;    ///< why it did not finish normally; empty when it did
    bool finished() const { return failure.isEmpty(); }
};

/** The path of the built mocapcut-cli (empty without one: call REQUIRE_CLI() first). */
inline QString cliPath()
{
#ifdef MOCAPCUT_CLI_PATH
    return QStringLiteral(MOCAPCUT_CLI_PATH);
#else
    return QString();
#endif
}

/**
 * Runs mocapcut-cli with args and waits for it. LANGUAGE, LC_ALL and LC_MESSAGES are removed
 * and LANG is C, so messages are English, unless options.env sets them. A run that does not
 * finish in time is killed; its exitCode is -1 and failure says what happened.
 */
inline CliRun runCli(const QStringList &args, const CliOptions &options = {})
{
    CliRun r;
    if (cliPath().isEmpty()) {
        r.failure = QStringLiteral("mocapcut-cli is not built");
        return r;
    }
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"LANGUAGE", "LC_ALL", "LC_MESSAGES"})
        env.remove(QLatin1String(name));
    env.insert(QStringLiteral("LANG"), QStringLiteral("C"));
    for (const auto &[name, value] : options.env)
        env.insert(name, value);
    p.setProcessEnvironment(env);
    if (!options.workingDirectory.isEmpty())
        p.setWorkingDirectory(options.workingDirectory);
    p.start(cliPath(), args);
    if (!options.input.isEmpty())
        p.write(options.input);
    p.closeWriteChannel();
    if (!p.waitForFinished(options.timeoutMs)) {
        r.failure = p.state() == QProcess::NotRunning
                        ? QStringLiteral("mocapcut-cli did not start: %1").arg(p.errorString())
                        : QStringLiteral("mocapcut-cli did not finish within %1 ms").arg(options.timeoutMs);
        p.kill();
        p.waitForFinished();
    } else if (p.exitStatus() != QProcess::NormalExit) {
        r.failure = QStringLiteral("mocapcut-cli crashed: %1").arg(p.errorString());
    } else {
        r.exitCode = p.exitCode();
    }
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    if (!r.finished())
        qWarning("mocapcut-cli %s: %s", qPrintable(args.join(QLatin1Char(' '))), qPrintable(r.failure));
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
