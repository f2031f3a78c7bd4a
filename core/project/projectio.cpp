// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectio.h"

#include "analysis/detector.h"
#include "analysis/featureextractor.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
#include "io/sha256.h"
#include "io/takereader.h"
#include "document/project.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>

namespace mocapcut {

bool loadProject(const QString &path, LoadedProject &out, LoadError &error, const ProgressCallback &progress)
{
    out = LoadedProject();
    out.path = QFileInfo(path).absoluteFilePath();
    if (!ProjectReader::readFile(out.path, out.data, error))
        return false;
    out.warnings << out.data.notes;
    const QString dir = QFileInfo(out.path).absolutePath();
    const qint64 total = static_cast<qint64>(out.data.takes.size()) * 1000;
    for (size_t i = 0; i < out.data.takes.size(); ++i) {
        TakeData &recorded = out.data.takes[i];
        QStringList candidates;
        if (!recorded.source.relativePath.isEmpty())
            candidates << QDir::cleanPath(QDir(dir).absoluteFilePath(recorded.source.relativePath));
        if (!recorded.source.absolutePath.isEmpty() && !candidates.contains(recorded.source.absolutePath))
            candidates << recorded.source.absolutePath;
        ProgressCallback takeProgress;
        if (progress)
            takeProgress = [&, i](qint64 done, qint64) { return progress(static_cast<qint64>(i) * 1000 + done, total); };
        bool loaded = false;
        LoadError lastError;
        for (const QString &p : candidates) {
            if (!QFileInfo::exists(p))
                continue;
            TakeData fresh;
            LoadError e;
            if (loadSource(p, recorded, fresh, e, takeProgress)) {
                if (fresh.source.state == SourceState::Changed)
                    out.warnings << fresh.source.stateMessage;
                recorded = std::move(fresh);
                loaded = true;
                break;
            }
            if (e.cancelled) {
                error = e;
                return false;
            }
            lastError = e;
        }
        if (!loaded) {
            recorded.source.state = SourceState::Missing;
            if (lastError.isError())
                recorded.source.stateMessage = QCoreApplication::translate("ProjectLoader", "%1 cannot be read: %2")
                                                   .arg(QDir::toNativeSeparators(recorded.source.absolutePath), lastError.toString());
            else
                recorded.source.stateMessage = missingSourceMessage(recorded.source.absolutePath);
            out.warnings << recorded.source.stateMessage;
        }
    }
    return true;
}

void applyLoadedProject(Project &project, LoadedProject loaded, bool markClean)
{
    project.clear();
    project.addTakes(std::move(loaded.data.takes));
    project.setExtraLabels(loaded.data.extraLabels);
    project.setPath(loaded.path);
    project.setDiskStamp(fileStampOf(loaded.path));
    // A migrated file is not modified by opening it: saving will write the current version.
    if (markClean)
        project.markSaved();
    else
        project.setModified();
}

ProjectContent projectContent(const Project &project)
{
    ProjectContent content;
    content.extraLabels = project.extraLabels();
    content.takes.reserve(static_cast<size_t>(project.takeCount()));
    for (const MotionDocument *doc : project.takes())
        content.takes.push_back(&doc->data());
    return content;
}

bool saveProject(Project &project, const QString &path, QString *error, bool overwriteChanged)
{
    const QString abs = QFileInfo(path).absoluteFilePath();
    // Saving to the file this session opened, which another program (or another MocapCut)
    // rewrote meanwhile: refuse rather than silently replace that work. Save As (a new name,
    // or a confirmed overwrite) passes overwriteChanged.
    const Project::DiskStamp recorded = project.diskStamp();
    if (!overwriteChanged && abs == project.path() && recorded.size >= 0 && QFileInfo::exists(abs)
        && !(fileStampOf(abs) == recorded)) {
        if (error)
            *error = QCoreApplication::translate("ProjectWriter",
                                                 "Cannot save %1: another program changed the file after it was opened here. "
                                                 "Saving would overwrite those changes; use Save As to keep both.")
                         .arg(QDir::toNativeSeparators(abs));
        return false;
    }
    if (!ProjectWriter::writeFile(projectContent(project), abs, error))
        return false;
    project.setPath(abs);
    project.setDiskStamp(fileStampOf(abs));
    project.markSaved();
    return true;
}

QString missingSourceMessage(const QString &absolutePath)
{
    return QCoreApplication::translate("ProjectLoader", "%1 was not found; its cuts are kept.").arg(QDir::toNativeSeparators(absolutePath));
}

int missingSourceCount(const std::vector<TakeData> &takes)
{
    return static_cast<int>(std::count_if(takes.begin(), takes.end(), [](const TakeData &t) { return t.source.state == SourceState::Missing; }));
}

QString describeSourceState(const SourceInfo &source)
{
    switch (source.state) {
    case SourceState::Ok:
        return QCoreApplication::translate("ProjectLoader", "OK");
    case SourceState::Missing:
    case SourceState::Changed:
        return source.stateMessage;
    }
    return {};
}

} // namespace mocapcut
