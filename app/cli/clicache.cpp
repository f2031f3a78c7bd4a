// SPDX-License-Identifier: GPL-3.0-or-later
#include "clicache.h"

#include "clicommand.h"
#include "cliproject.h"

#include "library/cachedchoice.h"

#include <QCoreApplication>
#include <QThread>

#include <algorithm>
#include <cstdio>
#ifdef Q_OS_WIN
#include <io.h>
#else
#include <unistd.h>
#endif

namespace mocapcut::cli {
namespace {

bool stderrIsTerminal()
{
#ifdef Q_OS_WIN
    return _isatty(_fileno(stderr)) != 0;
#else
    return isatty(fileno(stderr)) != 0;
#endif
}

} // namespace

void addCacheOptions(QCommandLineParser &parser, bool withJobs)
{
    parser.addOption(QCommandLineOption(QStringLiteral("cache-location"),
                                        QCoreApplication::translate("Cli", "Where the feature cache lives: 'project' (PROJECT.mocapcut-cache next to the project, the default) or 'user' (the user's cache folder)."),
                                        QStringLiteral("WHERE")));
    if (withJobs)
        parser.addOption(QCommandLineOption(QStringLiteral("jobs"),
                                            QCoreApplication::translate("Cli", "Analyse N takes in parallel when their feature cache is missing or stale (0 = one per core, the default)."),
                                            QStringLiteral("N")));
}

int cacheOptionsFromParser(const QCommandLineParser &parser, ProjectCacheOptions &options, bool rebuild)
{
    options.location = cacheLocationSetting();
    if (parser.isSet(QStringLiteral("cache-location"))) {
        const QString where = parser.value(QStringLiteral("cache-location"));
        if (where == QLatin1String("project"))
            options.location = CacheLocation::BesideProject;
        else if (where == QLatin1String("user"))
            options.location = CacheLocation::UserCache;
        else
            return usageError(QCoreApplication::translate("Cli", "--cache-location must be 'project' or 'user', not '%1'").arg(where));
    }
    if (parser.isSet(QStringLiteral("jobs"))) {
        bool ok = false;
        const int jobs = parser.value(QStringLiteral("jobs")).toInt(&ok);
        if (!ok || jobs < 0 || jobs > 256)
            return usageError(QCoreApplication::translate("Cli", "--jobs must be a whole number from 0 to 256, not '%1'")
                                  .arg(parser.value(QStringLiteral("jobs"))));
        options.jobs = jobs;
    }
    options.rebuild = rebuild;
    options.log = [](const QString &text) { writeErr(QCoreApplication::translate("Cli", "note: %1").arg(text) + QLatin1Char('\n')); };
    return ExitOk;
}

bool openCachedForCli(const QString &path, const ProjectCacheOptions &options, CachedProject &out)
{
    LoadError error;
    if (!openCachedProject(path, options, out, error)) {
        writeErr(error.toString() + QLatin1Char('\n'));
        return false;
    }
    if (!out.pending.empty()) {
        const int jobs = options.jobs > 0 ? options.jobs : std::max(1, QThread::idealThreadCount());
        const int pending = static_cast<int>(out.pending.size());
        writeErr(QCoreApplication::translate("Cli", "analysing %n take(s) without a feature cache (%1 at a time)", nullptr, pending).arg(jobs)
                 + QLatin1Char('\n'));
        const bool terminal = stderrIsTerminal();
        analyseCachedTakes(out, [terminal](int done, int total, const QString &name) {
            // On a terminal one line, rewritten: a thousand takes should not scroll a thousand
            // lines. In a log (no terminal to rewrite on) a line per tenth of the takes.
            if (terminal) {
                writeErr(QStringLiteral("\r[%1/%2] %3").arg(done).arg(total).arg(name));
                if (done == total)
                    writeErr(QStringLiteral("\n"));
            } else if (done == total || done % std::max(1, total / 10) == 0) {
                writeErr(QStringLiteral("[%1/%2] %3\n").arg(done).arg(total).arg(name));
            }
        });
    }
    printLoadWarnings(out.loaded);
    return true;
}

DetectorChoice automaticChoiceForCli(const CachedProject &project, const std::vector<CuratedTake> &curated)
{
    const int heldOut = std::min<int>(static_cast<int>(curated.size()), DetectorChooser::kMaxHeldOutTakes);
    const DetectorChoice choice = keptDetectorChoice(detectorChoicePath(project.cacheDir), curated, [heldOut] {
        writeErr(QCoreApplication::translate("Cli", "choosing the detector: %n curated take(s) each held out from the others…", nullptr, heldOut)
                 + QLatin1Char('\n'));
    });
    writeErr(choice.explanation() + QLatin1Char('\n'));
    return choice;
}

} // namespace mocapcut::cli
