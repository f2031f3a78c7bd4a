// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"
#include "model/takedata.h"

#include <QByteArray>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace mocapcut {

/**
 * Loading is a factory (docs/ARCHITECTURE.md, "Values, and who builds them"): these functions parse everything into plain
 * values and touch no QObject, so they can run on a worker thread
 * (QtConcurrent::run); the caller then swaps the result into a Project or
 * MotionDocument on its own thread. progress may be empty; returning false from
 * it cancels (error.cancelled = true).
 */

/**
 * Computes features for take, using the override when given and the
 * automatic bone map otherwise. Returns null with *message saying which bones
 * are missing when the map is incomplete.
 */
std::shared_ptr<const FeatureSignal> featuresForTake(const Take &take, const std::optional<BoneMapNames> &boneMapOverride,
                                                     QString *message, const ProgressCallback &progress = {});

/**
 * What loadSource() makes of recorded for a source at path with this hash and frame count,
 * before any motion or feature: the recorded cuts, labels and parameters, the source info,
 * and the Changed state (and dropped cuts) when the hash or the frame count differ from the
 * record. The feature cache uses it to open a take without reading it.
 */
TakeData takeWithSource(const TakeData &recorded, const QString &path, const QByteArray &sha, int frames);

/**
 * Reads the source at path into data: take, SHA-256, features and the chart's
 * detection output for data.params. data's cuts, labels and parameters are kept;
 * cuts beyond the new frame count are dropped. Sets data.source.state to Ok, or
 * Changed when data.source recorded a different hash or frame count (message
 * says what). Returns false (data untouched) when the file cannot be read.
 */
bool loadSource(const QString &path, const TakeData &recorded, TakeData &out, LoadError &error,
                const ProgressCallback &progress = {});

/**
 * A take to add to a project: reads path, computes features (with the bone map given,
 * else the automatic one) and, with detect, starts from the detector's candidates (not
 * an undo entry).
 */
bool loadNewTake(const QString &path, TakeData &out, LoadError &error, bool detect = true,
                 const ProgressCallback &progress = {}, const DetectionParams &params = {},
                 const std::optional<BoneMapNames> &boneMapOverride = std::nullopt, int animation = 0);

/**
 * Every take of path, one per animation (FBX, glTF and Collada files may hold several; BVH and
 * ASF/AMC one), as loadNewTake gives them, named "file – animation" when there are several.
 * wanted (when set) says which animation indices to load. False at the first one that fails.
 */
bool loadNewTakes(const QString &path, std::vector<TakeData> &out, LoadError &error, bool detect = true,
                  const ProgressCallback &progress = {}, const DetectionParams &params = {},
                  const std::optional<BoneMapNames> &boneMapOverride = std::nullopt,
                  const std::function<bool(int)> &wanted = {});

} // namespace mocapcut
