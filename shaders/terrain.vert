#version 330 core
#include "shadow_vertex.glsl"
#include "terrain_patch.glsl"

#include "frame_block.glsl"
#include "atmosphere.glsl"

out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;
flat out float vLevel;
out float vHole;
out vec4 vAtmosphere; // atmosphereAt: the haze and the fog here

void main() {
    PatchVertex v = patchVertex();
    vWorld = v.world;
    vNormal = v.normal;
    vUv = v.uv;
    vLevel = v.level;
    vHole = v.hole;
    passLightClip(v.world);
    vAtmosphere = atmosphereAt(v.world);
    gl_ClipDistance[0] = dot(vec4(v.world, 1.0), uClipPlane);
    gl_Position = uViewProjection * vec4(v.world, 1.0);
}
