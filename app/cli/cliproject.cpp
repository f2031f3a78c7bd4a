// SPDX-License-Identifier: GPL-3.0-or-later
#include "cliproject.h"

#include "clicommand.h"

#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectio.h"
#include "project/projectlock.h"
#include "io/projectformat.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace mocapcut::cli {

bool isProjectFile(const QString &path)
{
    return path.endsWith(QLatin1Char('.') + ProjectFormat::suffix(), Qt::CaseInsensitive)
        || path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
}

int loadProjectFile(const QString &path, Project &project)
{
    LoadedProject loaded;
    LoadError error;
    if (!loadProject(path, loaded, error)) {
        writeErr(error.toString() + QLatin1Char('\n'));
        return ExitBadInput;
    }
    printLoadWarnings(loaded);
    applyLoadedProject(project, std::move(loaded));
    return ExitOk;
}

void printLoadWarnings(const LoadedProject &loaded)
{
    for (const QString &w : std::as_const(loaded.warnings))
        writeErr(QCoreApplication::translate("Cli", "warning: %1").arg(w) + QLatin1Char('\n'));
    if (const int missing = missingSourceCount(loaded.data.takes))
        writeErr(QCoreApplication::translate("Cli", "hint: move the missing file(s) back, or give the take(s) their new place: "
                                                    "\"source\" in the project file, or Take \u25b8 Locate Source File\u2026 in the editor "
                                                    "(%n take(s) without a source file)",
                                             nullptr, missing)
                 + QLatin1Char('\n'));
}

QString missingSourceError(const MotionDocument &take)
{
    return QCoreApplication::translate("Cli", "%1: skipped: its source file is missing").arg(take.name());
}

bool takeMatches(const MotionDocument &take, int index, const QString &want)
{
    bool isIndex = false;
    const int number = want.toInt(&isIndex);
    const QString &path = take.source().absolutePath;
    return (isIndex && number == index + 1) || take.name() == want || QFileInfo(path).fileName() == want
        || (!path.isEmpty() && path == QFileInfo(want).absoluteFilePath());
}

int findTake(const Project &project, const QString &want)
{
    for (int i = 0; i < project.takeCount(); ++i)
        if (takeMatches(*project.take(i), i, want))
            return i;
    return -1;
}

int lockForWriting(ProjectLock &lock)
{
    if (lock.tryLock() != ProjectLock::Result::HeldByOther)
        return ExitOk;
    const QString file = QDir::toNativeSeparators(lock.projectPath());
    const QString holder = lock.holder();
    writeErr((holder.isEmpty() ? QCoreApplication::translate("Cli", "%1 is open in MocapCut; close it there first (the file was not changed)").arg(file)
                               : QCoreApplication::translate("Cli", "%1 is open in MocapCut (%2); close it there first (the file was not changed)").arg(file, holder))
             + QLatin1Char('\n'));
    return ExitBadInput;
}

} // namespace mocapcut::cli
