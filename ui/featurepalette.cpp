// SPDX-License-Identifier: GPL-3.0-or-later
#include "featurepalette.h"

#include <array>

namespace mocapcut {

QColor featureBoneColor(FeatureBone b)
{
    // Okabe-Ito hues (plus two lighter variants) arranged so every pair is one
    // family: arms are blues (left) / oranges (right), legs are greens (left) /
    // vermilion-purples (right). Upper bone = stronger tone, lower = lighter.
    static const std::array<QColor, kFeatureBoneCount> colors = {
        QColor(0x00, 0x72, 0xB2), // LeftUpperArm   blue
        QColor(0x56, 0xB4, 0xE9), // LeftForearm    sky blue
        QColor(0xD5, 0x5E, 0x00), // RightUpperArm  vermilion
        QColor(0xE6, 0x9F, 0x00), // RightForearm   orange
        QColor(0x00, 0x9E, 0x73), // LeftThigh      bluish green
        QColor(0x7F, 0xD1, 0x6B), // LeftShin       light green
        QColor(0xCC, 0x79, 0xA7), // RightThigh     reddish purple
        QColor(0xF0, 0xA8, 0xD0), // RightShin      light pink
        QColor(0x6B, 0x6B, 0x6B), // Central        neutral grey
    };
    const auto i = static_cast<size_t>(b);
    return i < colors.size() ? colors[i] : neutralBoneColor();
}

QColor neutralBoneColor()
{
    return QColor(0xB8, 0xBC, 0xC4);
}

} // namespace mocapcut
