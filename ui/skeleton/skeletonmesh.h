// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

namespace mocapcut {

/**
 * One vertex of the unit capsule: a direction on the unit sphere (also the
 * normal) and which end of the capsule it belongs to (t = 0 start, 1 end).
 * The vertex shader places it at mix(a, b, t) + frame * dir * radius(t), so a
 * single mesh draws bones (a != b) and joint spheres (a == b) with instancing.
 */
struct CapsuleVertex {
    float dir[3];
    float t;
};

/** Per-instance data: start (xyz, radius), end (xyz, radius), colour (rgba, linear 0..1). */
struct CapsuleInstance {
    float a[4];
    float b[4];
    float color[4];
};

struct CapsuleMesh {
    std::vector<CapsuleVertex> vertices;
    std::vector<std::uint16_t> indices; ///< triangles, counter-clockwise seen from outside
};

/**
 * Unit capsule along +Y: `segments` around the axis, `rings` per hemisphere
 * (the equator of each half is shared by the cylinder between them).
 */
CapsuleMesh makeCapsuleMesh(int segments = 16, int rings = 6);

} // namespace mocapcut
