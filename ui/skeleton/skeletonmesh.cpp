// SPDX-License-Identifier: GPL-3.0-or-later
#include "skeletonmesh.h"

#include <cmath>

namespace mocapcut {

CapsuleMesh makeCapsuleMesh(int segments, int rings)
{
    CapsuleMesh mesh;
    const double pi = 3.14159265358979323846;
    // Latitude rows from the bottom pole (t = 0) up to the top pole (t = 1).
    // The bottom hemisphere contributes rings + 1 rows ending at its equator,
    // the top hemisphere starts with its own equator row, so the quad strip
    // between the two equators is the cylinder.
    const int rowsPerHalf = rings + 1;
    const int rowCount = 2 * rowsPerHalf;
    const int ringVerts = segments + 1; // duplicated seam keeps indexing simple
    mesh.vertices.reserve(static_cast<size_t>(rowCount * ringVerts));
    for (int row = 0; row < rowCount; ++row) {
        const bool top = row >= rowsPerHalf;
        // Latitude in [-pi/2, 0] for the bottom half, [0, pi/2] for the top one.
        const int k = top ? row - rowsPerHalf : row;
        const double lat = top ? (pi / 2) * k / rings : -(pi / 2) + (pi / 2) * k / rings;
        const double y = std::sin(lat);
        const double r = std::cos(lat);
        for (int s = 0; s <= segments; ++s) {
            const double lon = 2 * pi * s / segments;
            CapsuleVertex v;
            v.dir[0] = static_cast<float>(r * std::cos(lon));
            v.dir[1] = static_cast<float>(y);
            v.dir[2] = static_cast<float>(-r * std::sin(lon));
            v.t = top ? 1.0f : 0.0f;
            mesh.vertices.push_back(v);
        }
    }
    for (int row = 0; row + 1 < rowCount; ++row) {
        for (int s = 0; s < segments; ++s) {
            const auto i0 = static_cast<std::uint16_t>(row * ringVerts + s);
            const auto i1 = static_cast<std::uint16_t>(i0 + 1);
            const auto i2 = static_cast<std::uint16_t>(i0 + ringVerts);
            const auto i3 = static_cast<std::uint16_t>(i2 + 1);
            // Longitude runs counter-clockwise seen from +Y (x = cos, z = -sin),
            // rows run upwards: (i0, i1, i3) and (i0, i3, i2) face outwards.
            mesh.indices.insert(mesh.indices.end(), {i0, i1, i3, i0, i3, i2});
        }
    }
    return mesh;
}

} // namespace mocapcut
