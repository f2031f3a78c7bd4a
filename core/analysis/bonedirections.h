// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/bonemap.h"
#include "model/take.h"

#include <vector>

namespace mocapcut {

/** Floats per frame of computeBoneDirections(): 8 limb bones x 3. */
constexpr int kBoneDirectionDims = 3 * kLimbBoneCount;

/**
 * The 8 limb bones (FeatureBone order) of every frame as unit vectors in the pelvis frame:
 * y = the central bone, x = start of the left thigh minus start of the right thigh made
 * orthogonal to y, z = x cross y. frameCount x 24 floats, row-major; empty when the map is
 * incomplete or does not fit the skeleton. Unlike the bone angles they tell a twist from an
 * arm circle (both keep the upper arms ~90 degrees from the spine); the label recognition of
 * the library detector uses them.
 */
std::vector<float> computeBoneDirections(const Take &take, const BoneMap &map);

/**
 * The lengths of the 9 feature bones (FeatureBone order) in the skeleton's rest pose (every
 * channel 0), in the file's units; empty when the map does not fit the skeleton. The same
 * performer's takes share a skeleton, so these tell performers apart: the library detector
 * learns each performer's cut convention from their own curated takes.
 */
std::vector<float> restBoneLengths(const Take &take, const BoneMap &map);

} // namespace mocapcut
