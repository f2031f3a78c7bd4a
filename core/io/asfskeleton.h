// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <QString>
#include <array>
#include <string>
#include <vector>

namespace mocapcut {

/** A degree of freedom of an ASF bone (or of the root's `order`). */
enum class AsfDof { Tx, Ty, Tz, Rx, Ry, Rz };

constexpr bool asfIsRotation(AsfDof d) { return d >= AsfDof::Rx; }
/** Axis 0/1/2 (X/Y/Z) of a degree of freedom. */
constexpr int asfDofAxis(AsfDof d) { return static_cast<int>(d) % 3; }

/**
 * One bone of an ASF skeleton as the file describes it. Bone 0 of an
 * AsfSkeleton is the root: its `axis` is the root orientation, its dofs the
 * root `order`, its direction/length zero.
 */
struct AsfBone {
    std::string name;                                   ///< as in the file (UTF-8)
    int line = 0;                                       ///< where the bone starts, for messages
    Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit vector, ASF global rest frame
    double length = 0.0;                                ///< file length units
    Eigen::Vector3d axisAngles = Eigen::Vector3d::Zero(); ///< radians, about X, Y, Z
    std::array<int, 3> axisOrder{{0, 1, 2}};            ///< application order of axisAngles (XYZ = X first)
    std::vector<AsfDof> dofs;                           ///< in AMC value order
    int parent = -1;
    std::vector<int> children;                          ///< in :hierarchy order
    int firstValue = 0;                                 ///< column of dofs[0] in an AMC frame buffer
    bool connected = false;                             ///< reachable from the root through :hierarchy
};

/** The parsed ASF: bones (root first) and the units the values are in. */
struct AsfSkeleton {
    std::vector<AsfBone> bones;
    bool anglesInDegrees = true;                        ///< `:units angle deg|rad`
    double lengthUnit = 1.0;                            ///< `:units length` (kept, not applied)
    double massUnit = 1.0;
    Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
    int valueCount = 0;                                 ///< total AMC values per frame

    /** Index of the bone with this name, or -1. */
    int indexOf(std::string_view name) const
    {
        for (size_t i = 0; i < bones.size(); ++i)
            if (bones[i].name == name)
                return static_cast<int>(i);
        return -1;
    }
};

} // namespace mocapcut
