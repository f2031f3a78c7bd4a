// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>

/** Small hand-written BVH texts shared by the BVH reader and writer tests. */
namespace bvhsamples {

/**
 * Two roots (the second without position channels), names with a colon, spaces
 * and a dot, position channels on a non-root joint in an unusual order, a joint
 * with CHANNELS 0, a named and two unnamed End Sites (one in upper case), '{' on
 * the JOINT line, and an End Site block on one line.
 */
inline QByteArray mixedLayouts()
{
    return QByteArrayLiteral(
        "HIERARCHY\n"
        "ROOT mixamorig:Hips\n"
        "{\n"
        "  OFFSET 0 0 0\n"
        "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "  JOINT Bip01 L UpperArm\n"
        "  {\n"
        "    OFFSET 1 2 3\n"
        "    CHANNELS 3 Xposition Yrotation Zposition\n"
        "    JOINT Bone.001 {\n"
        "      OFFSET 0 1 0\n"
        "      CHANNELS 1 Zrotation\n"
        "      End Site Bone.001_tip\n"
        "      {\n"
        "        OFFSET 0 1.5 0\n"
        "      }\n"
        "    }\n"
        "    JOINT NoChannels\n"
        "    {\n"
        "      OFFSET 0 0 1\n"
        "      CHANNELS 0\n"
        "      END SITE\n"
        "      {\n"
        "        OFFSET 0 0 1\n"
        "      }\n"
        "    }\n"
        "  }\n"
        "}\n"
        "ROOT Prop\n"
        "{\n"
        "  OFFSET 5 0 -2.5e1\n"
        "  CHANNELS 2 Yrotation Xrotation\n"
        "  End Site\n"
        "  { OFFSET 0 1 0 }\n"
        "}\n"
        "MOTION\n"
        "Frames: 2\n"
        "Frame Time: 0.5\n"
        "1 2 3 4 5 6 7 8 9 10 11 12\n"
        "-1 -2 -3 -4 -5 -6 -7 -8 -9 -10 -11 -12\n");
}

} // namespace bvhsamples
