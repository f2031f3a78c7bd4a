// SPDX-License-Identifier: GPL-3.0-or-later
#include "takeformat.h"

#include "assimpimportprocess.h"
#include "assimpreader.h"
#include "sha256.h"

#include <QCoreApplication>
#include <QDirIterator>
#include <QFileInfo>

namespace mocapcut {

namespace {

class BvhFormat : public TakeFormat {
public:
    QString dialogName() const override { return QCoreApplication::translate("TakeFormat", "BVH files"); }
    QString shortName() const override { return QStringLiteral("BVH"); }
    QStringList suffixes() const override { return {QStringLiteral("bvh")}; }
    bool hasSeveralAnimations() const override { return false; }
    bool read(const QString &path, Take &out, LoadError &error, const TakeReadRequest &request) const override
    {
        return BvhReader::readFile(path, out, error, request.progress, request.limits, request.sha256Hex);
    }
};

/** CMU ASF/AMC: the .amc is the take, its .asf skeleton is found beside it. */
class AsfAmcFormat : public TakeFormat {
public:
    QString dialogName() const override { return QCoreApplication::translate("TakeFormat", "CMU ASF/AMC"); }
    QString shortName() const override { return QStringLiteral("ASF/AMC"); }
    QStringList suffixes() const override { return {QStringLiteral("amc")}; }
    bool hasSeveralAnimations() const override { return false; }
    bool read(const QString &path, Take &out, LoadError &error, const TakeReadRequest &request) const override
    {
        if (!AsfAmcReader::readFile(path, QString(), out, error, request.progress, request.limits))
            return false;
        if (request.sha256Hex)
            *request.sha256Hex = Sha256::hashFile(path); // empty if the file became unreadable: the caller reports it
        return true;
    }
};

/**
 * A format read through Assimp (in its helper process when one is set, so a crash in Assimp
 * costs the read, not the editor). The three differ only in their names and extensions;
 * AssimpReader::conversionFor() knows each one's units and axes.
 */
class AssimpFormat : public TakeFormat {
public:
    AssimpFormat(const char *dialogName, const char *shortName, QStringList suffixes)
        : mDialogName(dialogName), mShortName(QString::fromLatin1(shortName)), mSuffixes(std::move(suffixes))
    {
    }
    QString dialogName() const override { return QCoreApplication::translate("TakeFormat", mDialogName); }
    QString shortName() const override { return mShortName; }
    QStringList suffixes() const override { return mSuffixes; }
    bool hasSeveralAnimations() const override { return true; }
    bool read(const QString &path, Take &out, LoadError &error, const TakeReadRequest &request) const override
    {
        const QString helper = AssimpImportProcess::helperPath();
        AssimpReadOptions options;
        options.animationIndex = request.animation;
        const bool ok = helper.isEmpty() ? AssimpReader::readFile(path, out, error, options, request.progress, request.limits)
                                         : AssimpImportProcess::readFile(helper, path, out, error, options, request.progress, request.limits);
        if (!ok)
            return false;
        if (request.sha256Hex)
            *request.sha256Hex = Sha256::hashFile(path);
        return true;
    }
    bool animationNames(const QString &path, QStringList &names, LoadError &error, const ReadLimits &limits) const override
    {
        const QString helper = AssimpImportProcess::helperPath();
        return helper.isEmpty() ? AssimpReader::animationNames(path, names, error, limits)
                                : AssimpImportProcess::animationNames(helper, path, names, error, limits);
    }

private:
    const char *mDialogName; ///< a QT_TRANSLATE_NOOP literal, translated when asked for
    QString mShortName;
    QStringList mSuffixes;
};

} // namespace

bool TakeFormat::animationNames(const QString &, QStringList &names, LoadError &, const ReadLimits &) const
{
    names = {QString()};
    return true;
}

const std::vector<const TakeFormat *> &TakeFormat::all()
{
    // An explicit list, as for the detectors: self-registering statics would be dropped by the
    // linker from the static library. Add new formats here, in the order the dialogs list them.
    static const BvhFormat bvh;
    static const AsfAmcFormat asfAmc;
    static const AssimpFormat fbx(QT_TRANSLATE_NOOP("TakeFormat", "FBX files"), "FBX", {QStringLiteral("fbx")});
    static const AssimpFormat gltf(QT_TRANSLATE_NOOP("TakeFormat", "glTF 2.0 files"), "glTF/GLB", {QStringLiteral("gltf"), QStringLiteral("glb")});
    static const AssimpFormat collada(QT_TRANSLATE_NOOP("TakeFormat", "Collada files"), "Collada", {QStringLiteral("dae")});
    static const std::vector<const TakeFormat *> formats{&bvh, &asfAmc, &fbx, &gltf, &collada};
    return formats;
}

const TakeFormat *TakeFormat::forSuffix(const QString &suffix)
{
    const QString lower = suffix.toLower();
    for (const TakeFormat *format : all())
        if (format->suffixes().contains(lower))
            return format;
    return nullptr;
}

const TakeFormat *TakeFormat::forPath(const QString &path)
{
    return forSuffix(QFileInfo(path).suffix());
}

QStringList takeSuffixes()
{
    QStringList out;
    for (const TakeFormat *format : TakeFormat::all())
        out << format->suffixes();
    return out;
}

QStringList takeFilesBelow(const QString &folder)
{
    QStringList patterns;
    for (const QString &suffix : takeSuffixes())
        patterns << QStringLiteral("*.") + suffix << QStringLiteral("*.") + suffix.toUpper();
    QStringList found;
    QDirIterator it(folder, patterns, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        found << it.next();
    found.sort();
    return found;
}

QString takeSuffixList()
{
    QStringList dotted;
    for (const QString &suffix : takeSuffixes())
        dotted << QStringLiteral(".") + suffix;
    return dotted.join(QLatin1String(", "));
}

QString takeFormatNames()
{
    QStringList names;
    for (const TakeFormat *format : TakeFormat::all())
        names << format->shortName();
    return names.join(QLatin1String(", "));
}

namespace {

QString patterns(const QStringList &suffixes)
{
    QStringList out;
    for (const QString &suffix : suffixes)
        out << QStringLiteral("*.") + suffix;
    return out.join(QLatin1Char(' '));
}

} // namespace

QString takeNameFilter()
{
    QStringList filters{QCoreApplication::translate("TakeFormat", "Motion capture takes (%1)").arg(patterns(takeSuffixes()))};
    for (const TakeFormat *format : TakeFormat::all())
        filters << QStringLiteral("%1 (%2)").arg(format->dialogName(), patterns(format->suffixes()));
    return filters.join(QLatin1String(";;"));
}

} // namespace mocapcut
