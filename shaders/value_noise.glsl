// Value noise in 2D and 3D: a hash per lattice point (Dave Hoskins' "hash without sine", which
// stays stable across GPUs and llvmpipe where sin-based hashes lose bits), blended with the
// smoothstep weight. Used by the sky's clouds and the terrain's layered material.

float valueHash(vec2 p) {
    p = fract(p * vec2(0.1031, 0.1030));
    p += dot(p, p.yx + 33.33);
    return fract((p.x + p.y) * p.x);
}

float valueHash(vec3 p) {
    p = fract(p * vec3(0.1031, 0.1030, 0.0973));
    p += dot(p, p.yzx + 33.33);
    return fract((p.x + p.y) * p.z);
}

float valueNoise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 w = f * f * (3.0 - 2.0 * f);
    return mix(mix(valueHash(i), valueHash(i + vec2(1.0, 0.0)), w.x),
               mix(valueHash(i + vec2(0.0, 1.0)), valueHash(i + vec2(1.0, 1.0)), w.x), w.y);
}

float valueNoise(vec3 p) {
    vec3 i = floor(p);
    vec3 f = fract(p);
    vec3 w = f * f * (3.0 - 2.0 * f);
    float x00 = mix(valueHash(i), valueHash(i + vec3(1, 0, 0)), w.x);
    float x10 = mix(valueHash(i + vec3(0, 1, 0)), valueHash(i + vec3(1, 1, 0)), w.x);
    float x01 = mix(valueHash(i + vec3(0, 0, 1)), valueHash(i + vec3(1, 0, 1)), w.x);
    float x11 = mix(valueHash(i + vec3(0, 1, 1)), valueHash(i + vec3(1, 1, 1)), w.x);
    return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}
