// A drifting layer of procedural clouds: value-noise fBm on a plane above the eye, seen along
// each sky direction, thinned toward the horizon (where the haze of the terrain meets the bare
// sky, so that seam stays closed) and lit brighter toward the sun.

#include "value_noise.glsl"

float cloudFbm(vec2 p) {
    float sum = 0.0;
    float amplitude = 0.5;
    const mat2 kTurn = mat2(1.6, 1.2, -1.2, 1.6); // x2 scale and a turn, so octaves do not align
    for (int i = 0; i < 5; ++i) {
        sum += amplitude * valueNoise(p);
        p = kTurn * p;
        amplitude *= 0.5;
    }
    return sum;
}

vec3 overClouds(vec3 sky, vec3 world, vec3 toSun, float cover, vec2 offset, vec3 light) {
    if (world.y <= 0.0 || cover <= 0.0) {
        return sky;
    }
    // The layer at height 1: a direction meets it at world.xz / world.y (bent a little near
    // the horizon so it does not run off to infinity).
    vec2 p = world.xz / (world.y + 0.1) * 1.5 + offset;
    float density = cloudFbm(p);
    float amount = smoothstep(1.0 - cover, 1.0 - cover + 0.25, density);
    amount *= smoothstep(0.02, 0.25, world.y);
    // Thick parts are darker underneath; forward scattering brightens the edges near the sun.
    float thickness = smoothstep(1.0 - cover, 1.0, density);
    float forward = pow(max(dot(world, toSun), 0.0), 6.0);
    vec3 cloud = light * (1.0 - 0.45 * thickness) * (1.0 + 1.5 * forward);
    return mix(sky, cloud, amount * 0.92);
}
