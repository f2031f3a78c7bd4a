#version 330 core
// Instanced capsule: one unit mesh, placed per instance between a and b with
// radii a.w / b.w. Zero-length instances are spheres (joints).
layout(location = 0) in vec4 aVertex;   // xyz: unit direction (= normal), w: end (0 = a, 1 = b)
layout(location = 1) in vec4 iA;        // start xyz, radius at start
layout(location = 2) in vec4 iB;        // end xyz, radius at end
layout(location = 3) in vec4 iColor;    // linear rgb, alpha

uniform mat4 uView;
uniform mat4 uProj;
uniform int uShadow;      // 1: flatten onto the floor along uLightDir
uniform float uFloorY;
uniform vec3 uLightDir;   // world direction the shadow light travels (y < 0)

out vec3 vNormal;         // view space
out vec3 vPos;            // view space
out vec4 vColor;
out float vWorldUp;       // world-space normal.y, for the hemisphere ambient

void main()
{
    vec3 axis = iB.xyz - iA.xyz;
    float len = length(axis);
    vec3 y = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
    vec3 helper = abs(y.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 x = normalize(cross(helper, y));
    vec3 z = cross(x, y);
    float t = aVertex.w;
    float r = mix(iA.w, iB.w, t);
    vec3 n = x * aVertex.x + y * aVertex.y + z * aVertex.z;
    vec3 world = mix(iA.xyz, iB.xyz, t) + n * r;
    if (uShadow == 1) {
        float h = max(world.y - uFloorY, 0.0);
        world = world + uLightDir * (h / -uLightDir.y);
        world.y = uFloorY;
    }
    vec4 viewPos = uView * vec4(world, 1.0);
    vPos = viewPos.xyz;
    vNormal = mat3(uView) * n;
    vWorldUp = n.y;
    vColor = iColor;
    gl_Position = uProj * viewPos;
}
