#version 330 core
#include "sky_clouds.glsl"

in vec3 vDirection; // the cube's own position: sample direction; world direction times uScaleRatio

uniform samplerCube uSky;
uniform vec3 uScaleRatio;
uniform bool uSkyFogEnabled;
uniform vec3 uSkyFogColour;
uniform float uFogSkyBlend;
// The Preetham sky's sun disc and clouds, drawn per pixel over the baked cube.
uniform bool uSunDisc;
uniform vec3 uToSun;        // world space, unit
uniform float uSunCos;      // cos of the disc's angular radius
uniform vec3 uSunRadiance;  // at the disc's centre, through the air
uniform bool uClouds;
uniform float uCloudCover;
uniform vec2 uCloudOffset;  // the layer's drift so far
uniform vec3 uCloudLight;   // a cloud's colour in full sun

out vec4 fragColour;

void main() {
    vec3 sky = texture(uSky, vDirection).rgb;
    vec3 world = normalize(vDirection * uScaleRatio);
    if (uSunDisc) {
        float cosToSun = dot(world, uToSun);
        if (cosToSun > uSunCos) {
            // Limb darkening, I(mu) / I(1) = 1 - u (1 - mu) with u = 0.6 (the visible sun's
            // usual linear coefficient), mu the cos of the angle at the sun's surface.
            float r = sqrt(max(1.0 - cosToSun * cosToSun, 0.0)) / sqrt(1.0 - uSunCos * uSunCos);
            float mu = sqrt(max(1.0 - r * r, 0.0));
            sky += uSunRadiance * (1.0 - 0.6 * (1.0 - mu));
        }
    }
    if (uClouds) {
        sky = overClouds(sky, world, uToSun, uCloudCover, uCloudOffset, uCloudLight);
    }
    if (uSkyFogEnabled) {
        // Thicker toward the horizon, as distance fog would be on a real horizon.
        float horizon = 1.0 - clamp(normalize(vDirection).y * 2.0, 0.0, 1.0);
        sky = mix(sky, uSkyFogColour, uFogSkyBlend * horizon);
    }
    fragColour = vec4(sky, 1.0);
}
