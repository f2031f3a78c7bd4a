// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/skeleton.h"

#include <Eigen/Geometry>

namespace mocapcut {

/**
 * A joint's local transform in one row of motion, as forward kinematics reads it: the
 * writers that turn channel values into another format's rotations and translations
 * (glTF, FBX) share these so the files they write agree with each other and with the
 * skeleton view.
 */

/** The joint's rotation channels composed in file order (identity when it has none). */
Eigen::Quaterniond channelRotation(const Joint &joint, const float *row);

/** The joint's offset with each component a position channel names replaced by its value. */
Eigen::Vector3d channelTranslation(const Joint &joint, const float *row);

bool hasRotationChannel(const Joint &joint);
bool hasPositionChannel(const Joint &joint);

} // namespace mocapcut
