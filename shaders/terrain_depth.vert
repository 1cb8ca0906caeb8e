#version 330 core
// Depth-only terrain for shadow maps.
#include "terrain_patch.glsl"

uniform mat4 uDepthViewProjection; // the shadow pass's light view

out vec3 vWorld;
out float vHole;

void main() {
    PatchVertex v = patchVertex();
    vWorld = v.world;
    vHole = v.hole;
    gl_Position = uDepthViewProjection * vec4(vWorld, 1.0);
}
