#include "takereader.h"

#include "assimpimportprocess.h"
#include "assimpreader.h"
#include "sha256.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

bool readTake(const QString &path, Take &out, LoadError &error, const ProgressCallback &progress,
              const ReadLimits &limits, QByteArray *sha256Hex)
{
    error = LoadError();
    if (sha256Hex)
        sha256Hex->clear();
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("bvh"))
        return BvhReader::readFile(path, out, error, progress, limits, sha256Hex);
    if (suffix == QLatin1String("amc")) {
        if (!AsfAmcReader::readFile(path, QString(), out, error, progress, limits))
            return false;
        if (sha256Hex)
            *sha256Hex = Sha256::hashFile(path); // empty if the file became unreadable: the caller reports it
        return true;
    }
    if (AssimpReader::handlesSuffix(suffix)) {
        const QString helper = AssimpImportProcess::helperPath();
        const bool ok = helper.isEmpty() ? AssimpReader::readFile(path, out, error, {}, progress, limits)
                                         : AssimpImportProcess::readFile(helper, path, out, error, {}, progress, limits);
        if (!ok)
            return false;
        if (sha256Hex)
            *sha256Hex = Sha256::hashFile(path);
        return true;
    }
    error.file = path;
    if (suffix == QLatin1String("asf"))
        error.message = QCoreApplication::translate("TakeReader", "an .asf file holds only a skeleton; open one of its .amc motion files instead");
    else
        error.message = QCoreApplication::translate("TakeReader", "unknown file type '%1'; MocapCut reads .bvh, .amc (with its .asf), .fbx, .gltf, .glb and .dae files")
                            .arg(suffix.isEmpty() ? QFileInfo(path).fileName() : QStringLiteral(".") + suffix);
    return false;
}

} // namespace mocapcut
