#include "takereader.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

bool readTake(const QString &path, Take &out, LoadError &error, const ProgressCallback &progress,
              const ReadLimits &limits)
{
    error = LoadError();
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("bvh"))
        return BvhReader::readFile(path, out, error, progress, limits);
    if (suffix == QLatin1String("amc"))
        return AsfAmcReader::readFile(path, QString(), out, error, progress, limits);
    error.file = path;
    if (suffix == QLatin1String("asf"))
        error.message = QCoreApplication::translate("TakeReader", "an .asf file holds only a skeleton; open one of its .amc motion files instead");
    else
        error.message = QCoreApplication::translate("TakeReader", "unknown file type '%1'; MocapCut reads .bvh and .amc (with its .asf) files")
                            .arg(suffix.isEmpty() ? QFileInfo(path).fileName() : QStringLiteral(".") + suffix);
    return false;
}

} // namespace mocapcut
