// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectclips.h"

#include "clicommand.h"
#include "textcolumns.h"

#include "project/libraryclips.h"
#include "project/projectio.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <set>

namespace mocapcut::cli {
namespace {

QByteArray clipsJson(const std::vector<LibraryClip> &clips, const QString &label)
{
    QJsonArray list;
    for (const LibraryClip &c : clips) {
        QJsonObject o{{QStringLiteral("take"), c.takeName},
                      {QStringLiteral("takeIndex"), c.take + 1},
                      {QStringLiteral("clip"), c.clip + 1},
                      {QStringLiteral("label"), c.label},
                      {QStringLiteral("start"), c.first},
                      {QStringLiteral("end"), c.last},
                      {QStringLiteral("frames"), c.frameCount()},
                      {QStringLiteral("seconds"), tidy(c.seconds())},
                      {QStringLiteral("excluded"), c.excluded}};
        if (c.loop.isSet())
            o.insert(QStringLiteral("loop"), QJsonObject{{QStringLiteral("start"), c.loop.first},
                                                         {QStringLiteral("end"), c.loop.last},
                                                         {QStringLiteral("frames"), c.loop.frameCount()},
                                                         {QStringLiteral("seconds"), tidy(c.loop.frameCount() * c.frameTime)}});
        else
            o.insert(QStringLiteral("loop"), QJsonValue::Null);
        list.append(o);
    }
    const QJsonObject root{{QStringLiteral("label"), label}, {QStringLiteral("count"), int(clips.size())}, {QStringLiteral("clips"), list}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString clipsText(const std::vector<LibraryClip> &clips, const QString &label)
{
    QString out = QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                      .arg(padToWidth(QCoreApplication::translate("Cli", "take"), -14), padToWidth(QCoreApplication::translate("Cli", "clip"), 4), padToWidth(QCoreApplication::translate("Cli", "frames"), -13), padToWidth(QCoreApplication::translate("Cli", "length"), 8),
                           padToWidth(QCoreApplication::translate("Cli", "loop"), -13), padToWidth(QCoreApplication::translate("Cli", "excluded"), -8), QCoreApplication::translate("Cli", "label"));
    std::set<int> takes;
    for (const LibraryClip &c : clips) {
        takes.insert(c.take);
        const QString range = QStringLiteral("%1\u2013%2").arg(c.first).arg(c.last);
        const QString loop = c.loop.isSet() ? QStringLiteral("%1\u2013%2").arg(c.loop.first).arg(c.loop.last) : QStringLiteral("\u2013");
        out += QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                   .arg(padToWidth(c.takeName, -14))
                   .arg(c.clip + 1, 4)
                   .arg(padToWidth(range, -13))
                   .arg(padToWidth(QCoreApplication::translate("Cli", "%1 s").arg(c.seconds(), 0, 'f', 2), 8))
                   .arg(padToWidth(loop, -13))
                   .arg(padToWidth(c.excluded ? QCoreApplication::translate("Cli", "yes") : QString(), -8))
                   .arg(c.label);
    }
    const QString takesText = QCoreApplication::translate("Cli", "%n take(s)", nullptr, int(takes.size()));
    if (label.trimmed().isEmpty())
        out += QCoreApplication::translate("Cli", "%n labelled clip(s) in %1", nullptr, int(clips.size())).arg(takesText);
    else
        out += QCoreApplication::translate("Cli", "%n clip(s) labelled \u201c%1\u201d in %2", nullptr, int(clips.size())).arg(label.trimmed(), takesText);
    return out + QLatin1Char('\n');
}

} // namespace

int printLibraryClips(const LoadedProject &project, const QString &label, bool json)
{
    const std::vector<LibraryClip> clips = findLibraryClips(project.data.takes, label);
    writeOut(json ? clipsJson(clips, label.trimmed()) : clipsText(clips, label).toUtf8());
    return ExitOk;
}

} // namespace mocapcut::cli
