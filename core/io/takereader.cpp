// SPDX-License-Identifier: GPL-3.0-or-later
#include "takereader.h"

#include "model/regularfile.h"
#include "takeformat.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace mocapcut {

namespace {

void unknownType(const QString &path, const QString &suffix, LoadError &error)
{
    error.file = path;
    // A missing path without a file type is a mistyped folder ("nosuchdir/", "takes_2026"), not
    // a file of an unknown type.
    if (const QString why = notRegularFileReason(path); suffix.isEmpty() && !QFileInfo::exists(path))
        error.message = why;
    else if (suffix == QLatin1String("asf"))
        error.message = QCoreApplication::translate("TakeReader", "an .asf file holds only a skeleton; open one of its .amc motion files instead");
    else
        error.message = QCoreApplication::translate("TakeReader", "unknown file type '%1'; MocapCut reads %2 files")
                            .arg(suffix.isEmpty() ? QFileInfo(path).fileName() : QStringLiteral(".") + suffix, takeSuffixList());
}

} // namespace

bool readTake(const QString &path, Take &out, LoadError &error, const ProgressCallback &progress,
              const ReadLimits &limits, QByteArray *sha256Hex, int animation)
{
    error = LoadError();
    if (sha256Hex)
        sha256Hex->clear();
    const QString suffix = QFileInfo(path).suffix().toLower();
    const TakeFormat *format = TakeFormat::forSuffix(suffix);
    if (!format) {
        unknownType(path, suffix, error);
        return false;
    }
    return format->read(path, out, error, TakeReadRequest{progress, limits, sha256Hex, animation});
}

bool takeAnimations(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits)
{
    error = LoadError();
    names.clear();
    const QString suffix = QFileInfo(path).suffix().toLower();
    const TakeFormat *format = TakeFormat::forSuffix(suffix);
    if (!format) {
        unknownType(path, suffix, error);
        return false;
    }
    if (!format->animationNames(path, names, error, limits))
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
