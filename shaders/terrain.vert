#version 330 core
#include "terrain_patch.glsl"

uniform mat4 uViewProjection;
uniform vec4 uClipPlane;

out vec3 vWorld;
out vec2 vUv;
flat out float vLevel;

void main() {
    PatchVertex v = patchVertex();
    vWorld = v.world;
    vUv = v.uv;
    vLevel = v.level;
    gl_ClipDistance[0] = dot(vec4(v.world, 1.0), uClipPlane);
    gl_Position = uViewProjection * vec4(v.world, 1.0);
}
