// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectwriter.h"

#include "bonemapjson.h"
#include "projectformat.h"
#include "projectreader.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QSaveFile>
#include <QStorageInfo>
#include <algorithm>
#include <cerrno>

namespace mocapcut {

namespace {
QString stateName(CutState s)
{
    return s == CutState::Confirmed ? QStringLiteral("confirmed") : QStringLiteral("candidate");
}
QString kindName(Candidate::Kind k)
{
    switch (k) {
    case Candidate::Kind::Maximum: return QStringLiteral("maximum");
    case Candidate::Kind::Minimum: return QStringLiteral("minimum");
    case Candidate::Kind::Score: return QStringLiteral("score");
    }
    return QStringLiteral("maximum");
}

/** "first", "last", "label", "confidence" of each suggestion (also the proposal record's labels). */
QJsonArray suggestionsToJson(const SuggestedLabels &labels)
{
    QJsonArray out;
    for (const SuggestedLabel &g : labels) {
        QJsonObject o;
        o.insert(QStringLiteral("first"), g.first);
        o.insert(QStringLiteral("last"), g.last);
        o.insert(QStringLiteral("label"), g.label);
        o.insert(QStringLiteral("confidence"), g.confidence);
        out.append(o);
    }
    return out;
}

QJsonValue proposalToJson(const ProposalRecord &p)
{
    if (!p.isSet())
        return QJsonValue::Null;
    QJsonArray cuts;
    for (int f : p.cuts)
        cuts.append(f);
    QJsonObject out{{QStringLiteral("method"), p.method},
                    {QStringLiteral("frameTime"), p.frameTime},
                    {QStringLiteral("cuts"), cuts},
                    {QStringLiteral("labels"), suggestionsToJson(p.labels)}};
    if (p.labelsFromOtherPerformers) // optional: absent means false
        out.insert(QStringLiteral("labelsFromOtherPerformers"), true);
    return out;
}
}

QJsonObject ProjectWriter::takeToJson(const TakeData &d, const QString &projectDir)
{
    QJsonObject take;
    take.insert(QStringLiteral("name"), d.name);
    QJsonObject src;
    const QString abs = QDir::cleanPath(d.source.absolutePath);
    src.insert(QStringLiteral("relative"), projectDir.isEmpty() ? QString() : QDir(projectDir).relativeFilePath(abs));
    src.insert(QStringLiteral("absolute"), abs);
    src.insert(QStringLiteral("sha256"), QString::fromLatin1(d.source.sha256));
    src.insert(QStringLiteral("frameCount"), d.cuts.frameCount());
    if (d.source.animation > 0)
        src.insert(QStringLiteral("animation"), d.source.animation);
    take.insert(QStringLiteral("source"), src);
    if (d.boneMapOverride) {
        take.insert(QStringLiteral("boneMap"), boneMapToJson(*d.boneMapOverride));
    } else {
        take.insert(QStringLiteral("boneMap"), QJsonValue::Null);
    }
    QJsonObject det;
    det.insert(QStringLiteral("method"), d.params.method);
    det.insert(QStringLiteral("param"), d.params.param);
    det.insert(QStringLiteral("cutoffHz"), d.params.cutoffHz);
    det.insert(QStringLiteral("minGapSeconds"), d.params.minGapSeconds);
    take.insert(QStringLiteral("detection"), det);
    QJsonArray cuts;
    for (const Cut &c : d.cuts.cuts()) {
        QJsonObject cut;
        cut.insert(QStringLiteral("frame"), c.frame);
        cut.insert(QStringLiteral("state"), stateName(c.state));
        if (!c.isConfirmed() || !c.evidence.detector.isEmpty()) {
            QJsonObject ev;
            ev.insert(QStringLiteral("kind"), kindName(c.evidence.kind));
            // float -> double is exact, and the reader narrows back to the same float.
            ev.insert(QStringLiteral("swingLeft"), static_cast<double>(c.evidence.swingLeft));
            ev.insert(QStringLiteral("swingRight"), static_cast<double>(c.evidence.swingRight));
            ev.insert(QStringLiteral("ratio"), static_cast<double>(c.evidence.ratio));
            ev.insert(QStringLiteral("score"), static_cast<double>(c.evidence.score));
            ev.insert(QStringLiteral("param"), static_cast<double>(c.evidence.param));
            ev.insert(QStringLiteral("detector"), c.evidence.detector);
            cut.insert(QStringLiteral("evidence"), ev);
        }
        cuts.append(cut);
    }
    take.insert(QStringLiteral("cuts"), cuts);
    QJsonArray clips;
    for (const ClipAttributes &a : d.cuts.allClipAttributes()) {
        QJsonObject clip;
        clip.insert(QStringLiteral("label"), a.label);
        clip.insert(QStringLiteral("excluded"), a.excluded);
        QJsonValue loop(QJsonValue::Null);
        if (a.loop.isSet()) {
            QJsonObject o{{QStringLiteral("first"), a.loop.first}, {QStringLiteral("last"), a.loop.last}};
            if (a.loop.cycles > 0)
                o.insert(QStringLiteral("cycles"), a.loop.cycles);
            loop = o;
        }
        clip.insert(QStringLiteral("loop"), loop);
        clips.append(clip);
    }
    take.insert(QStringLiteral("clips"), clips);
    QJsonArray rejected;
    for (int f : d.cuts.rejectedFrames())
        rejected.append(f);
    take.insert(QStringLiteral("rejected"), rejected);
    take.insert(QStringLiteral("suggestions"), suggestionsToJson(d.suggestions));
    if (!d.dismissed.empty()) {
        QJsonArray dismissed;
        for (const DismissedSuggestion &g : d.dismissed)
            dismissed.append(QJsonObject{{QStringLiteral("first"), g.first}, {QStringLiteral("last"), g.last}, {QStringLiteral("label"), g.label}});
        take.insert(QStringLiteral("dismissed"), dismissed);
    }
    take.insert(QStringLiteral("proposal"), proposalToJson(d.proposal));
    if (d.editedMs > 0)
        take.insert(QStringLiteral("edited"), QDateTime::fromMSecsSinceEpoch(d.editedMs).toUTC().toString(Qt::ISODateWithMs));
    return take;
}

QJsonObject ProjectWriter::toJson(const ProjectContent &content, const QString &projectPath)
{
    const QString dir = projectPath.isEmpty() ? QString() : QFileInfo(projectPath).absolutePath();
    QJsonObject root;
    root.insert(QStringLiteral("format"), QLatin1String(ProjectFormat::formatName()));
    root.insert(QStringLiteral("formatVersion"), ProjectFormat::kCurrentVersion);
    root.insert(QStringLiteral("generator"), QStringLiteral("MocapCut " MOCAPCUT_VERSION));
    root.insert(QStringLiteral("labels"), QJsonArray::fromStringList(content.extraLabels));
    QJsonArray takes;
    for (const TakeData *take : content.takes)
        takes.append(takeToJson(*take, dir));
    root.insert(QStringLiteral("takes"), takes);
    return root;
}

namespace {

/**
 * Why saving at path failed, in words a user can act on. QSaveFile often loses the
 * system's reason (a full disk reaches commit() as "Unknown error"), so the reason
 * is taken from errno right after the failing call and, failing that, from the
 * folder itself (free space, read-only mount, permissions).
 */
QString saveFailureReason(const QSaveFile &file, const QString &path, int savedErrno, qint64 bytesNeeded)
{
    const QFileInfo info(path);
    const QString folder = info.absolutePath();
    const QString nativeFolder = QDir::toNativeSeparators(folder);
    const QStorageInfo storage(folder);
    const bool storageKnown = storage.isValid() && storage.isReady();
    if (savedErrno == ENOSPC || savedErrno == EDQUOT || file.error() == QFileDevice::ResourceError
        || (storageKnown && storage.bytesAvailable() >= 0 && storage.bytesAvailable() < bytesNeeded)) {
        const QLocale locale;
        return QCoreApplication::translate("ProjectWriter", "the disk is full: the project needs %1 and only %2 are free on %3. "
                                                            "Free some space or save the project on another disk.")
            .arg(locale.formattedDataSize(bytesNeeded), locale.formattedDataSize(std::max<qint64>(storage.bytesAvailable(), 0)),
                 QDir::toNativeSeparators(storageKnown ? storage.rootPath() : folder));
    }
    if (savedErrno == EROFS || (storageKnown && storage.isReadOnly()))
        return QCoreApplication::translate("ProjectWriter", "the folder %1 is on a read-only disk; save the project somewhere else.")
            .arg(nativeFolder);
    if (!QFileInfo(folder).isDir())
        return QCoreApplication::translate("ProjectWriter", "the folder %1 does not exist.").arg(nativeFolder);
    if (info.isDir())
        return QCoreApplication::translate("ProjectWriter", "%1 is a folder, not a file.").arg(QDir::toNativeSeparators(info.absoluteFilePath()));
    if (savedErrno == EACCES || savedErrno == EPERM || !QFileInfo(folder).isWritable() || (info.exists() && !info.isWritable()))
        return QCoreApplication::translate("ProjectWriter", "permission denied: you may not write in the folder %1; save the project somewhere else.")
            .arg(nativeFolder);
    return QCoreApplication::translate("ProjectWriter", "the file could not be written (%1).").arg(file.errorString());
}

} // namespace

bool ProjectWriter::writeFile(const ProjectContent &content, const QString &path, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = QCoreApplication::translate("ProjectWriter", "Cannot save %1: %2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    const int existing = ProjectReader::peekVersion(path);
    if (existing > ProjectFormat::kCurrentVersion)
        return fail(QCoreApplication::translate("ProjectWriter",
                                                "the file was written by a newer MocapCut (format version %1); it is left untouched.")
                        .arg(existing));
    const QByteArray json = QJsonDocument(toJson(content, QFileInfo(path).absoluteFilePath())).toJson(QJsonDocument::Indented);
    QSaveFile file(path);
    errno = 0;
    if (!file.open(QIODevice::WriteOnly)) {
        const int savedErrno = errno;
        return fail(saveFailureReason(file, path, savedErrno, json.size()));
    }
    // flush() before commit(): a write error (ENOSPC) is then still reported with its errno.
    if (file.write(json) != json.size() || !file.flush()) {
        const int savedErrno = errno;
        const QString why = saveFailureReason(file, path, savedErrno, json.size());
        file.cancelWriting();
        return fail(why);
    }
    if (!file.commit()) {
        const int savedErrno = errno;
        return fail(saveFailureReason(file, path, savedErrno, json.size()));
    }
    return true;
}

FileStamp fileStampOf(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return {};
    return {info.size(), info.lastModified().toMSecsSinceEpoch()};
}


} // namespace mocapcut
