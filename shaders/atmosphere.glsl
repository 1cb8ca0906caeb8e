// Aerial perspective: the air between the eye and a surface scatters the sky's light toward the
// eye and hides the surface behind it, the more the longer the path. The light it scatters is
// taken from the sky cube at the horizon behind the surface (or the sky itself above it), so
// far land and water end in exactly the colour of the sky beside them: no seam at the horizon.
#include "frame_block.glsl"

uniform samplerCube uSky;

vec3 applyHaze(vec3 colour, vec3 toEye) {
    if (uHazeDensity <= 0.0) {
        return colour;
    }
    float distanceToEye = length(toEye);
    vec3 away = -toEye / max(distanceToEye, 1e-6);
    vec3 behind = vec3(away.x, max(away.y, 0.0), away.z) / uSkyStretch;
    vec3 sky = texture(uSky, behind + vec3(0.0, 1e-4, 0.0)).rgb;
    return mix(colour, sky, 1.0 - exp(-distanceToEye * uHazeDensity));
}
