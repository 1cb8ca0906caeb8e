#version 330 core
// Depth-only terrain for shadow maps.
#include "terrain_patch.glsl"

uniform mat4 uViewProjection;

out vec3 vWorld;

void main() {
    vWorld = patchVertex().world;
    gl_Position = uViewProjection * vec4(vWorld, 1.0);
}
