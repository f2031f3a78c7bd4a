#version 330 core
layout(location = 0) in vec2 aCorner;   // -1..1
uniform mat4 uView;
uniform mat4 uProj;
uniform float uFloorY;
uniform vec2 uCenter;
uniform float uExtent;
out vec2 vWorld;

void main()
{
    vWorld = uCenter + aCorner * uExtent;
    gl_Position = uProj * uView * vec4(vWorld.x, uFloorY, vWorld.y, 1.0);
}
