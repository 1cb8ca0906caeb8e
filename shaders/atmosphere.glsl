// Aerial perspective and the distance fog, worked out per vertex (atmosphereAt, in the vertex
// stage) and applied per fragment as `colour * a + rgb` of the interpolated result: both change
// slowly over a triangle, and per fragment their sky tap and exponentials were 7% of a frame on a
// software rasteriser.
//
// Aerial perspective: the air between the eye and a surface scatters the sky's light toward the
// eye and hides the surface behind it, the more the longer the path. The light it scatters is
// taken from the sky cube at the horizon behind the surface (or the sky itself above it), so
// far land and water end in exactly the colour of the sky beside them: no seam at the horizon.
// The distance fog (fog.glsl) then covers both.
#include "frame_block.glsl"
#include "fog.glsl"

uniform samplerCube uSky;

// What the air does to a surface at `world` (world space): its colour becomes
// colour * a + rgb.
vec4 atmosphereAt(vec3 world) {
    vec3 toEye = uEye - world;
    float distanceToEye = length(toEye);
    float haze = 0.0;
    vec3 sky = vec3(0.0);
    if (uHazeDensity > 0.0) {
        vec3 away = -toEye / max(distanceToEye, 1e-6);
        vec3 behind = vec3(away.x, max(away.y, 0.0), away.z) / uSkyStretch;
        sky = textureLod(uSky, behind + vec3(0.0, 1e-4, 0.0), 0.0).rgb;
        haze = 1.0 - exp(-distanceToEye * uHazeDensity);
    }
    float fog = fogAmount(distanceToEye, world.y);
    return vec4(sky * (haze * (1.0 - fog)) + uFogColour * fog, (1.0 - haze) * (1.0 - fog));
}
