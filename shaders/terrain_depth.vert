#version 330 core
// Depth-only terrain for shadow maps.
#include "terrain_patch.glsl"

uniform mat4 uDepthViewProjection; // the shadow pass's light view

out vec3 vWorld;

void main() {
    vWorld = patchVertex().world;
    gl_Position = uDepthViewProjection * vec4(vWorld, 1.0);
}
