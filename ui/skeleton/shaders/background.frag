#version 330 core
// Soft vertical gradient with a light vignette, dithered against banding.
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;

void main()
{
    vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
    vec2 q = vUv - 0.5;
    c *= 1.0 - 0.25 * dot(q, q);
    float noise = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
    c += (noise - 0.5) / 255.0;
    fragColor = vec4(c, 1.0);
}
