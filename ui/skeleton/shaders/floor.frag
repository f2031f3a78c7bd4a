#version 330 core
// Procedural floor: anti-aliased minor/major grid lines (fwidth), the two
// floor axes of the file, a soft contact shadow under the root, all fading
// out with distance so there is no hard edge to the world.
in vec2 vWorld;

uniform float uStep;          // minor cell size, file units
uniform float uMajorEvery;    // minor cells per major cell
uniform float uGridAlpha;     // 0 hides the lines, keeps the shadow
uniform vec2 uFadeCenter;
uniform float uFadeRadius;
uniform vec2 uBlobCenter;
uniform float uBlobRadius;
uniform vec3 uAxisColorA;     // line along view X (z = 0)
uniform vec3 uAxisColorB;     // line along view Z (x = 0)

out vec4 fragColor;

float gridLine(vec2 coord, float widthPx)
{
    vec2 w = fwidth(coord);
    vec2 g = abs(fract(coord - 0.5) - 0.5) / max(w, vec2(1e-6));
    return 1.0 - min(min(g.x, g.y) / widthPx, 1.0);
}

vec4 over(vec4 top, vec4 bottom)
{
    float a = top.a + bottom.a * (1.0 - top.a);
    vec3 c = a > 0.0 ? (top.rgb * top.a + bottom.rgb * bottom.a * (1.0 - top.a)) / a : vec3(0.0);
    return vec4(c, a);
}

void main()
{
    vec2 p = vWorld;
    float d = length(p - uFadeCenter);
    float fade = 1.0 - smoothstep(uFadeRadius * 0.35, uFadeRadius, d);

    vec2 minorCoord = p / uStep;
    float density = max(fwidth(minorCoord).x, fwidth(minorCoord).y);
    float minor = gridLine(minorCoord, 1.0) * (1.0 - smoothstep(0.12, 0.35, density));
    float major = gridLine(p / (uStep * uMajorEvery), 1.4);

    vec2 axisPx = abs(p) / max(fwidth(p), vec2(1e-6));
    float axisA = 1.0 - min(axisPx.y / 1.6, 1.0);
    float axisB = 1.0 - min(axisPx.x / 1.6, 1.0);

    float blob = exp(-dot(p - uBlobCenter, p - uBlobCenter) / (uBlobRadius * uBlobRadius));

    vec4 c = vec4(0.0, 0.0, 0.0, 0.10 * fade + 0.30 * blob);
    vec3 lineColor = vec3(0.72, 0.74, 0.78);
    c = over(vec4(lineColor, uGridAlpha * fade * max(0.16 * minor, 0.36 * major)), c);
    c = over(vec4(uAxisColorA, uGridAlpha * fade * 0.75 * axisA), c);
    c = over(vec4(uAxisColorB, uGridAlpha * fade * 0.75 * axisB), c);
    fragColor = c;
}
