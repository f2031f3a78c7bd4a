// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/bonemap.h"

#include <QColor>

namespace mocapcut {

/**
 * Colour of a feature bone, shared by the 3D skeleton view and the bone-angle
 * curves of the signal chart so users can match a curve to a limb at a glance.
 *
 * Based on the Okabe-Ito colour-blind-safe palette: each left/right pair uses
 * two related hues (a darker and a lighter variant of the same family), upper
 * segments are the saturated member and lower segments the lighter one, left is
 * the "cool"/"blue" member of a pair and right the "warm" member. The central
 * bone is a neutral dark grey so it never competes with the limbs.
 */
QColor featureBoneColor(FeatureBone b);

/** Colour of bones that are not feature bones (and of joints). */
QColor neutralBoneColor();

} // namespace mocapcut
