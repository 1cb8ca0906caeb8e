#version 330 core
// Bakes one face of the Preetham sky (core/PreethamSky.hpp has the model and its sources): the
// Perez distribution of luminance and chromaticity, scaled to the zenith's, converted to linear
// sRGB. The sun's disc and the clouds are drawn over it per pixel (skybox.frag).
#include "cube_face.glsl"

in vec2 vUv;
uniform int uFace;
uniform vec3 uScaleRatio; // the sky cube's stretch: texel directions are world directions / it
uniform vec3 uToSun;      // world space, unit, above the horizon
uniform vec3 uPerezA;     // Perez's A..E for (Y, x, y)
uniform vec3 uPerezB;
uniform vec3 uPerezC;
uniform vec3 uPerezD;
uniform vec3 uPerezE;
// PreethamSky::zenithScale: (Y, x, y) at the zenith (Y in kcd/m^2) over Perez's value there, one
// value per sky, made on the CPU rather than a second Perez evaluation per texel.
uniform vec3 uZenithScale;
uniform float uBrightness; // kcd/m^2 to linear colour
uniform vec3 uGround;     // below the horizon, as a fraction of the horizon's colour
uniform vec3 uWhiteBalance; // equal-energy white to (1, 1, 1) (core/PreethamSky.hpp)

out vec4 fragColour;

vec3 perez(float cosTheta, float gamma) {
    float cosGamma = cos(gamma);
    return (1.0 + uPerezA * exp(uPerezB / max(cosTheta, 0.01))) *
           (1.0 + uPerezC * exp(uPerezD * gamma) + uPerezE * cosGamma * cosGamma);
}

vec3 yxyToLinearRgb(vec3 c) {
    float y = max(c.z, 1e-4);
    vec3 xyz = vec3(c.y / y * c.x, c.x, (1.0 - c.y - c.z) / y * c.x);
    return mat3(3.2406, -0.9689, 0.0557, -1.5372, 1.8758, -0.2040, -0.4986, 0.0415, 1.0570) * xyz;
}

void main() {
    vec3 world = normalize(cubeFaceDirection(uFace, vUv) * uScaleRatio);
    // Below the horizon the sky is seen at the horizon (the model ends there), darkened toward
    // the ground colour.
    vec3 seen = normalize(vec3(world.x, max(world.y, 0.0), world.z) + vec3(0.0, 1e-4, 0.0));
    float gamma = acos(clamp(dot(seen, uToSun), -1.0, 1.0));
    vec3 yxy = uZenithScale * perez(seen.y, gamma);
    vec3 sky = max(yxyToLinearRgb(yxy) * uWhiteBalance, vec3(0.0)) * uBrightness;
    if (world.y < 0.0) {
        sky *= mix(vec3(1.0), uGround, clamp(-world.y * 4.0, 0.0, 1.0));
    }
    fragColour = vec4(sky, 1.0);
}
