// SPDX-License-Identifier: GPL-3.0-or-later
#include "takereader.h"

#include "assimpimportprocess.h"
#include "assimpreader.h"
#include "sha256.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

namespace {

void unknownType(const QString &path, const QString &suffix, LoadError &error)
{
    error.file = path;
    if (suffix == QLatin1String("asf"))
        error.message = QCoreApplication::translate("TakeReader", "an .asf file holds only a skeleton; open one of its .amc motion files instead");
    else
        error.message = QCoreApplication::translate("TakeReader", "unknown file type '%1'; MocapCut reads .bvh, .amc (with its .asf), .fbx, .gltf, .glb and .dae files")
                            .arg(suffix.isEmpty() ? QFileInfo(path).fileName() : QStringLiteral(".") + suffix);
}

} // namespace

bool readTake(const QString &path, Take &out, LoadError &error, const ProgressCallback &progress,
              const ReadLimits &limits, QByteArray *sha256Hex, int animation)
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
        AssimpReadOptions options;
        options.animationIndex = animation;
        const bool ok = helper.isEmpty() ? AssimpReader::readFile(path, out, error, options, progress, limits)
                                         : AssimpImportProcess::readFile(helper, path, out, error, options, progress, limits);
        if (!ok)
            return false;
        if (sha256Hex)
            *sha256Hex = Sha256::hashFile(path);
        return true;
    }
    unknownType(path, suffix, error);
    return false;
}

bool takeAnimations(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits)
{
    error = LoadError();
    names.clear();
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("bvh") || suffix == QLatin1String("amc")) {
        names << QString();
        return true;
    }
    if (!AssimpReader::handlesSuffix(suffix)) {
        unknownType(path, suffix, error);
        return false;
    }
    const QString helper = AssimpImportProcess::helperPath();
    if (!(helper.isEmpty() ? AssimpReader::animationNames(path, names, error, limits)
                           : AssimpImportProcess::animationNames(helper, path, names, error, limits)))
        return false;
    if (names.isEmpty()) {
        error.file = path;
        error.message = QCoreApplication::translate("AssimpReader", "no animation in %1").arg(QFileInfo(path).fileName());
        return false;
    }
    return true;
}

QString takeDisplayName(const QString &path, const QStringList &names, int index)
{
    const QString base = QFileInfo(path).completeBaseName();
    if (names.size() <= 1)
        return base;
    const QString name = index >= 0 && index < names.size() ? names[index].trimmed() : QString();
    // Unnamed or identically named animations are told apart by their number.
    const bool unique = !name.isEmpty() && names.count(names[index]) == 1;
    return unique ? QStringLiteral("%1 \u2013 %2").arg(base, name) : QStringLiteral("%1 \u2013 %2").arg(base).arg(index + 1);
}

} // namespace mocapcut
