// SPDX-License-Identifier: GPL-3.0-or-later
#include "takereader.h"

#include "amcparser.h"
#include "asfamcconverter.h"
#include "asfparser.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace mocapcut {

namespace {

/**
 * CMU names motions <subject>_<trial>.amc beside <subject>.asf; other sets keep
 * a single .asf per folder. Returns an empty string when neither is found.
 */
QString findAsfBeside(const QString &amcPath)
{
    const QFileInfo amc(amcPath);
    const QDir dir = amc.absoluteDir();
    const QString stem = amc.completeBaseName();
    const int underscore = stem.indexOf(QLatin1Char('_'));
    if (underscore > 0) {
        const QString prefix = stem.left(underscore);
        for (const QString &suffix : {QStringLiteral(".asf"), QStringLiteral(".ASF")}) {
            const QString candidate = dir.filePath(prefix + suffix);
            if (QFileInfo::exists(candidate))
                return candidate;
        }
    }
    const QString same = dir.filePath(stem + QStringLiteral(".asf"));
    if (QFileInfo::exists(same))
        return same;
    const QStringList all = dir.entryList({QStringLiteral("*.asf"), QStringLiteral("*.ASF")}, QDir::Files);
    if (all.size() == 1)
        return dir.filePath(all.first());
    return QString();
}

/**
 * Maps file (kept open by the caller for as long as data is used) so that a huge
 * file is never read in: a 2 GB file of garbage fails on its first line at the
 * cost of one page. Falls back to reading when the file cannot be mapped.
 */
bool readWholeFile(QFile &file, const ReadLimits &limits, QByteArray &data, LoadError &error)
{
    const QString path = file.fileName();
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        error.file = path;
        error.message = why;
        return false;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        error.file = path;
        error.message = QCoreApplication::translate("AsfAmcReader", "cannot open the file: %1").arg(file.errorString());
        return false;
    }
    if (file.size() > limits.maxFileBytes) {
        error.file = path;
        error.message = QCoreApplication::translate("AsfAmcReader", "the file is larger than %1 MiB")
                            .arg(limits.maxFileBytes / (1024 * 1024));
        return false;
    }
    if (file.size() > 0) {
        if (const uchar *mapped = file.map(0, file.size())) {
            data = QByteArray::fromRawData(reinterpret_cast<const char *>(mapped), file.size());
            return true;
        }
    }
    data = file.readAll();
    if (data.size() != file.size()) {
        error.file = path;
        error.message = QCoreApplication::translate("AsfAmcReader", "cannot read the file: %1").arg(file.errorString());
        return false;
    }
    return true;
}

} // namespace

bool AsfAmcReader::readFile(const QString &amcPath, const QString &asfPath, Take &out,
                            LoadError &error, const ProgressCallback &progress,
                            const ReadLimits &limits)
{
    error = LoadError();
    QString skeletonPath = asfPath;
    if (skeletonPath.isEmpty()) {
        skeletonPath = findAsfBeside(amcPath);
        if (skeletonPath.isEmpty()) {
            error.file = amcPath;
            error.message = QCoreApplication::translate(
                "AsfAmcReader", "no skeleton file found for this motion: expected %1 or a single .asf file in the same folder")
                                .arg(QStringLiteral("<subject>.asf"));
            return false;
        }
    }

    QFile asfFile(skeletonPath); // owns the mapping behind asfData
    QByteArray asfData;
    if (!readWholeFile(asfFile, limits, asfData, error))
        return false;
    QStringList warnings;
    AsfSkeleton asf;
    if (!AsfParser::parse(asfData, skeletonPath, asf, warnings, error, limits))
        return false;

    QFile amcFile(amcPath); // owns the mapping behind amcData
    QByteArray amcData;
    if (!readWholeFile(amcFile, limits, amcData, error))
        return false;
    AsfAmcConverter converter(asf);
    AmcMotion motion;
    if (!AmcParser::parse(amcData, amcPath, asf, converter, motion, warnings, error, progress, limits))
        return false;

    Take take;
    take.skeleton = converter.skeleton();
    take.motion.assign(std::move(motion.rows), motion.frameCount, take.skeleton.channelCount(), motion.frameTime);
    take.sourcePath = QFileInfo(amcPath).absoluteFilePath();
    take.formatName = QStringLiteral("ASF/AMC");
    take.warnings = warnings;
    take.upAxis = UpAxis::Y; // Acclaim/CMU skeletons are Y-up
    out = std::move(take);
    return true;
}

} // namespace mocapcut
