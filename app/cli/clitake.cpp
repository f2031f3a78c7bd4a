// SPDX-License-Identifier: GPL-3.0-or-later
#include "clitake.h"

#include "clicommand.h"

#include "analysis/bonemap.h"
#include "analysis/detector.h"
#include "analysis/featureextractor.h"
#include "io/bonemapjson.h"
#include "io/takereader.h"

#include <QCoreApplication>

namespace mocapcut::cli {

bool parseFrameRange(const QString &text, int &first, int &last, bool singleFrameOk)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 2)
        return false;
    bool okA = false, okB = false;
    first = parts[0].trimmed().toInt(&okA);
    last = parts[1].trimmed().toInt(&okB);
    return okA && okB && first >= 0 && (singleFrameOk ? last >= first : last > first);
}

bool loadTake(const QString &path, Take &take, int animation)
{
    LoadError error;
    if (readTake(path, take, error, {}, {}, nullptr, animation))
        return true;
    writeErr(error.toString() + QLatin1Char('\n'));
    return false;
}

void addAnimationOption(QCommandLineParser &parser)
{
    parser.addOption(QCommandLineOption(QStringLiteral("animation"),
                                        QCoreApplication::translate("Cli", "Which animation of an FBX, glTF or Collada file is the take "
                                                                           "(0-based, default 0; `info` lists them)."),
                                        QStringLiteral("N"), QStringLiteral("0")));
}

int animationFromOptions(const QCommandLineParser &parser, int &animation)
{
    bool ok = false;
    animation = parser.value(QStringLiteral("animation")).toInt(&ok);
    if (!ok || animation < 0)
        return usageError(QCoreApplication::translate("Cli", "--animation must be an animation number (0, 1, ...), not '%1'")
                              .arg(parser.value(QStringLiteral("animation"))));
    return ExitOk;
}

bool computeTakeFeatures(const QString &path, const Take &take, FeatureSignal &features,
                         const std::optional<BoneMapNames> &boneMap)
{
    const BoneMapResult map = boneMap ? boneMapFromNames(take.skeleton, *boneMap) : detectBoneMap(take.skeleton);
    if (!map.ok()) {
        writeErr(QCoreApplication::translate("Cli", "%1: %2\n").arg(path, map.message));
        return false;
    }
    QString error;
    if (!computeFeatures(take, map.map, features, &error)) {
        writeErr(QCoreApplication::translate("Cli", "%1: %2\n").arg(path, error));
        return false;
    }
    return true;
}

namespace {
QString detectorIds()
{
    QStringList ids;
    for (const Detector *d : Detector::all())
        ids << d->id();
    return ids.join(QLatin1String(", "));
}
bool allowsAll(MethodChoice m) { return m == MethodChoice::OneOrAll || m == MethodChoice::OneOrAllOrLibrary; }
bool allowsLibrary(MethodChoice m) { return m == MethodChoice::OneOrLibrary || m == MethodChoice::OneOrAllOrLibrary; }
}

void addBoneMapOption(QCommandLineParser &parser)
{
    parser.addOption(QCommandLineOption(QStringLiteral("bone-map"),
                                        QCoreApplication::translate("Cli", "Map the feature bones to the joints in this JSON file "
                                                                           "({\"leftUpperArm\": [\"LeftArm\", \"LeftForeArm\"], ...}) "
                                                                           "instead of finding them from the joint names."),
                                        QStringLiteral("FILE.json")));
}

int boneMapFromOptions(const QCommandLineParser &parser, std::optional<BoneMapNames> &boneMap)
{
    boneMap.reset();
    if (!parser.isSet(QStringLiteral("bone-map")))
        return ExitOk;
    BoneMapNames names;
    LoadError error;
    if (!readBoneMapFile(parser.value(QStringLiteral("bone-map")), names, error)) {
        writeErr(error.toString() + QLatin1Char('\n'));
        return ExitBadInput;
    }
    boneMap = names;
    return ExitOk;
}

void addDetectionOptions(QCommandLineParser &parser, MethodChoice methods)
{
    const DetectionParams defaults;
    const QString ids = allowsLibrary(methods) ? detectorIds() + QStringLiteral(", ") + QLatin1String(kLibraryMethodId) : detectorIds();
    if (allowsAll(methods))
        parser.addOption(QCommandLineOption(QStringLiteral("method"),
                                            QCoreApplication::translate("Cli", "Detector to score: %1, or all (default all).").arg(ids),
                                            QStringLiteral("ID"), QStringLiteral("all")));
    else if (allowsLibrary(methods))
        parser.addOption(QCommandLineOption(QStringLiteral("method"),
                                            QCoreApplication::translate("Cli", "Detector to use: %1 (default %2; with --library, the one "
                                                                               "the project's curated takes favour).")
                                                .arg(ids, QLatin1String(kDefaultMethod)),
                                            QStringLiteral("ID"), QLatin1String(kDefaultMethod)));
    else
        parser.addOption(QCommandLineOption(QStringLiteral("method"),
                                            QCoreApplication::translate("Cli", "Detector to use: %1 (default %2).")
                                                .arg(ids, QLatin1String(kDefaultMethod)),
                                            QStringLiteral("ID"), QLatin1String(kDefaultMethod)));
    parser.addOption(QCommandLineOption(QStringLiteral("param"),
                                        QCoreApplication::translate("Cli", "Detector sensitivity, 0 to 1 (default %1).").arg(defaults.param),
                                        QStringLiteral("P"), QString::number(defaults.param)));
    parser.addOption(QCommandLineOption(QStringLiteral("cutoff"),
                                        QCoreApplication::translate("Cli", "Low-pass cutoff of the feature signal in Hz (default %1).").arg(defaults.cutoffHz),
                                        QStringLiteral("HZ"), QString::number(defaults.cutoffHz)));
    parser.addOption(QCommandLineOption(QStringLiteral("min-gap"),
                                        QCoreApplication::translate("Cli", "Minimum gap between cuts in seconds, for detectors that use it (default: the detector's own)."),
                                        QStringLiteral("SECONDS"), QString::number(defaults.minGapSeconds)));
}

int detectionParamsFromOptions(const QCommandLineParser &parser, DetectionParams &params, MethodChoice methods)
{
    params = DetectionParams();
    params.method = parser.value(QStringLiteral("method"));
    if (allowsAll(methods) && params.method == QLatin1String("all")) {
        params.method.clear();
    } else if (allowsLibrary(methods) && params.method == QLatin1String(kLibraryMethodId)) {
        // the caller builds the library
    } else if (!Detector::find(params.method)) {
        QString ids = detectorIds();
        if (allowsLibrary(methods))
            ids += QStringLiteral(", ") + QLatin1String(kLibraryMethodId);
        if (allowsAll(methods))
            return usageError(QCoreApplication::translate("Cli", "unknown method '%1'; available: %2, all").arg(params.method, ids));
        return usageError(QCoreApplication::translate("Cli", "unknown method '%1'; available: %2").arg(params.method, ids));
    }
    bool ok = false;
    params.param = parser.value(QStringLiteral("param")).toDouble(&ok);
    if (!ok || !(params.param >= 0.0 && params.param <= 1.0))
        return usageError(QCoreApplication::translate("Cli", "--param must be a number from 0 to 1, not '%1'")
                              .arg(parser.value(QStringLiteral("param"))));
    params.cutoffHz = parser.value(QStringLiteral("cutoff")).toDouble(&ok);
    if (!ok || !(params.cutoffHz > 0.0 && params.cutoffHz < 1e6))
        return usageError(QCoreApplication::translate("Cli", "--cutoff must be a positive frequency in Hz, not '%1'")
                              .arg(parser.value(QStringLiteral("cutoff"))));
    params.minGapSeconds = parser.value(QStringLiteral("min-gap")).toDouble(&ok);
    if (!ok || !(params.minGapSeconds >= 0.0 && params.minGapSeconds < 1e6))
        return usageError(QCoreApplication::translate("Cli", "--min-gap must be a number of seconds (0 or more), not '%1'")
                              .arg(parser.value(QStringLiteral("min-gap"))));
    return ExitOk;
}

} // namespace mocapcut::cli
