#version 330 core
// Bakes one face of the procedural sky: an elevation gradient with a sun disc and glow.
#include "cube_face.glsl"

in vec2 vUv;
uniform int uFace;
uniform vec3 uToSun;
uniform vec3 uZenith;
uniform vec3 uHorizon;
uniform vec3 uGround;
uniform vec3 uSunColour;
uniform float uSunCos; // cos of the sun's angular radius

out vec4 fragColour;

void main() {
    vec3 dir = cubeFaceDirection(uFace, vUv);
    float elevation = dir.y;
    vec3 sky = elevation >= 0.0 ? mix(uHorizon, uZenith, pow(elevation, 0.5))
                                : mix(uHorizon, uGround, clamp(-elevation * 4.0, 0.0, 1.0));
    float cosToSun = dot(dir, normalize(uToSun));
    float glow = pow(max(cosToSun, 0.0), 64.0) * 0.35;
    float disc = smoothstep(uSunCos - 0.0015, uSunCos + 0.0005, cosToSun);
    fragColour = vec4(sky + uSunColour * (glow + disc * 4.0), 1.0);
}
