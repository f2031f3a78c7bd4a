// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/motion.h"
#include "model/take.h"

namespace mocapcut {

/**
 * Frames [first, last] of a take as a loop whose last blendFrames frames are eased into
 * the frames that lead into its first one, so playing last -> first is one step of the
 * captured motion instead of a jump.
 *
 * Frame last - blendFrames + k (k = 1 ... blendFrames) is blended with weight
 * smoothstep(k / blendFrames) towards frame first - blendFrames + k - 1 (so the loop's
 * last frame becomes the frame just before its first one): joint rotations by quaternion
 * slerp (converted back to each joint's own channel order, on the Euler branch nearest
 * the frame's own angles, so curves do not flip by 360 degrees), position channels
 * linearly. The target root position is carried forward by the root's ground-plane
 * travel over one loop, so a jog keeps going forward instead of being pulled back to
 * where it started; the height is blended as is. When the take has no frames before the
 * loop (first - blendFrames < 1: frame 0 may be a reference T-pose) the frames are eased
 * towards the first pose itself (carried the same way), with weights k / (blendFrames + 1).
 *
 * blendFrames is clamped to [0, (last - first) / 2]; 0 returns the frames unchanged.
 */
Motion loopWithSeamBlend(const Take &take, int first, int last, int blendFrames);

} // namespace mocapcut
