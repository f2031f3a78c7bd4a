#pragma once

#include "analysis/analysisresult.h"
#include "analysis/detectionparams.h"
#include "model/take.h"

#include <QCommandLineParser>
#include <QString>

namespace mocapcut::cli {

/** Reads a take; on failure prints LoadError::toString() on stderr and returns false. */
bool loadTake(const QString &path, Take &take);

/**
 * Bone map + features of a loaded take; on failure prints "file: message" on
 * stderr (the bone-map message says which bones are missing) and returns false.
 */
bool computeTakeFeatures(const QString &path, const Take &take, FeatureSignal &features);

/** Adds --method, --param, --cutoff and --min-gap to a parser. */
void addDetectionOptions(QCommandLineParser &parser);

/**
 * Reads those options into params. Returns ExitOk, or prints a usage error and
 * returns ExitUsage for an unknown method or a value out of range.
 */
int detectionParamsFromOptions(const QCommandLineParser &parser, DetectionParams &params);

} // namespace mocapcut::cli
