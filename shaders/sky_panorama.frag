#version 330 core
// Bakes one cube face from an equirectangular panorama (longitude along x, latitude along y,
// top row of the image = straight up).
#include "cube_face.glsl"

in vec2 vUv;
uniform int uFace;
uniform sampler2D uPanorama;

out vec4 fragColour;

void main() {
    vec3 dir = cubeFaceDirection(uFace, vUv);
    const float kPi = 3.14159265358979;
    vec2 uv = vec2(atan(dir.z, dir.x) / (2.0 * kPi) + 0.5, acos(clamp(dir.y, -1.0, 1.0)) / kPi);
    fragColour = vec4(texture(uPanorama, uv).rgb, 1.0);
}
