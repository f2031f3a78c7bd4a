// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/bonemap.h"
#include "model/loaderror.h"

#include <QJsonObject>
#include <QString>

namespace mocapcut {

/**
 * A bone map as JSON: {"leftUpperArm": ["LeftArm", "LeftForeArm"], ..., "central": ["Hips",
 * "Spine1"]}, the feature bone ids of featureBoneId(), each with the joint nearer the root
 * first. The project file stores a take's override this way, and `mocapcut-cli --bone-map
 * FILE.json` reads it (also wrapped as {"boneMap": {...}}, the shape `info` prints bones in).
 */
QJsonObject boneMapToJson(const BoneMapNames &names);

/** Parses the object; on failure returns false with *problem naming the bone and what was expected. */
bool boneMapFromJson(const QJsonObject &object, BoneMapNames &names, QString *problem);

/** Reads a bone-map file; the error names the file (and the JSON line/column when it is not JSON). */
bool readBoneMapFile(const QString &path, BoneMapNames &names, LoadError &error);

} // namespace mocapcut
