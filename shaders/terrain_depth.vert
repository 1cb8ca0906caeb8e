#version 330 core
// Depth-only terrain for shadow maps.
#include "terrain_patch.glsl"

uniform mat4 uViewProjection;

void main() {
    gl_Position = uViewProjection * vec4(patchVertex().world, 1.0);
}
