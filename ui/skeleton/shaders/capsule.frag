#version 330 core
// Studio lighting in view space (key + fill + hemisphere ambient + rim), so the
// skeleton is always well lit whatever the orbit. Colours arrive linear.
in vec3 vNormal;
in vec3 vPos;
in vec4 vColor;
in float vWorldUp;

uniform int uShadow;
uniform vec4 uShadowColor;

out vec4 fragColor;

void main()
{
    if (uShadow == 1) {
        fragColor = uShadowColor;
        return;
    }
    vec3 n = normalize(vNormal);
    vec3 v = normalize(-vPos);
    if (dot(n, v) < 0.0)
        n = -n;
    const vec3 key = normalize(vec3(-0.45, 0.75, 0.55));
    const vec3 fill = normalize(vec3(0.7, 0.1, 0.5));
    float kd = max(dot(n, key), 0.0);
    float fd = max(dot(n, fill), 0.0);
    float hemi = 0.5 + 0.5 * vWorldUp;
    vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.30, 0.32, 0.36), hemi);
    vec3 base = vColor.rgb;
    vec3 c = base * (ambient + 0.95 * kd + 0.28 * fd);
    float spec = pow(max(dot(n, normalize(key + v)), 0.0), 40.0);
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
    c += vec3(0.22) * spec + vec3(0.10, 0.11, 0.13) * rim;
    c = pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
    fragColor = vec4(c, vColor.a);
}
