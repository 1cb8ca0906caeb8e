#version 330 core
#include "shadow_vertex.glsl"
#include "gerstner.glsl"
#include "frame_block.glsl"
#include "atmosphere.glsl"

layout(location = 0) in vec2 aUnit; // rest-plane position in [-1, 1]^2 (times uExtent / 2)

uniform float uLevel;
uniform float uExtent;        // grid side length, world units
uniform float uTextureRepeat; // repeats across the grid
uniform vec2 uScroll;         // texture offset, speed * t

out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;
out float vJacobian; // gerstnerEvaluate's: below 1 where crests bunch up
out vec4 vAtmosphere; // atmosphereAt: the haze and the fog here

void main() {
    // The grid is unit-sized so its extent (water.horizontalScale, which follows the terrain) is
    // a uniform, not a rebuild.
    vec2 aRest = aUnit * (0.5 * uExtent);
    vec3 displaced;
    vec3 normal;
    gerstnerEvaluate(aRest, displaced, normal, vJacobian);
    vWorld = displaced + vec3(0.0, uLevel, 0.0);
    vNormal = normal;
    // The texture follows the rest position, so it scrolls but does not swim with the waves.
    vUv = (aRest / uExtent + 0.5) * uTextureRepeat + uScroll;
    passLightClip(vWorld);
    vAtmosphere = atmosphereAt(vWorld);
    gl_ClipDistance[0] = dot(vec4(vWorld, 1.0), uClipPlane);
    gl_Position = uViewProjection * vec4(vWorld, 1.0);
}
