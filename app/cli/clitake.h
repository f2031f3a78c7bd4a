// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "model/bonemap.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"
#include "model/take.h"

#include <QCommandLineParser>
#include <QString>
#include <optional>

namespace mocapcut::cli {

/**
 * Reads --range "A:B" (0-based inclusive frames, 0 <= A, and A < B, or A <= B with
 * singleFrameOk); false when the text is not such a range.
 */
bool parseFrameRange(const QString &text, int &first, int &last, bool singleFrameOk = false);

/** Reads a take (animation: which of the file's animations); on failure prints LoadError::toString() on stderr and returns false. */
bool loadTake(const QString &path, Take &take, int animation = 0);

/** Adds --animation N (which animation of an FBX, glTF or Collada file is the take; 0-based). */
void addAnimationOption(QCommandLineParser &parser);

/** Reads --animation into animation (0 without it). Returns ExitOk, or prints a usage error and returns ExitUsage. */
int animationFromOptions(const QCommandLineParser &parser, int &animation);

/**
 * Bone map + features of a loaded take; on failure prints "file: message" on
 * stderr (the bone-map message says which bones are missing) and returns false.
 */
bool computeTakeFeatures(const QString &path, const Take &take, FeatureSignal &features,
                         const std::optional<BoneMapNames> &boneMap = std::nullopt);

/** Adds --bone-map FILE.json (the joints of the feature bones, see io/bonemapjson.h). */
void addBoneMapOption(QCommandLineParser &parser);

/**
 * Reads --bone-map into boneMap (left empty without the option). Returns ExitOk, or
 * prints the file's problem and returns ExitBadInput.
 */
int boneMapFromOptions(const QCommandLineParser &parser, std::optional<BoneMapNames> &boneMap);

/** Which --method values a command takes: one detector, also "all" (evaluate), or also "library". */
enum class MethodChoice { One, OneOrAll, OneOrLibrary, OneOrAllOrLibrary };

/** The detector of detect, export, loop and features without --method: the one with the fewest edits held out (docs/EVALUATION.md). */
inline constexpr const char *kDefaultMethod = ChangePointDetector::kId;

/**
 * Adds --method, --param, --cutoff and --min-gap to a parser: every verb that runs a
 * detector declares them here, so their names, defaults and help read the same everywhere.
 */
void addDetectionOptions(QCommandLineParser &parser, MethodChoice methods = MethodChoice::One);

/**
 * Reads those options into params. Returns ExitOk, or prints a usage error and
 * returns ExitUsage for an unknown method or a value out of range. With OneOrAll,
 * "--method all" leaves params.method empty.
 */
int detectionParamsFromOptions(const QCommandLineParser &parser, DetectionParams &params,
                               MethodChoice methods = MethodChoice::One);

} // namespace mocapcut::cli
