// Gerstner waves: the formula of terrain::GerstnerWaves (libterrain/src/core/GerstnerWaves.cpp),
// term for term, so the GPU surface matches the CPU one (tests/gl/GerstnerGLTest.cpp checks it).
// The uniforms are set by terrain::GerstnerUniforms (libterrain/src/render/GerstnerUniforms).
// With theta_i = k_i dot(D_i, xz) + phase_i, where phase_i = phase - w t already reduced to
// [-pi, pi] on the CPU in double precision (so long run times lose no precision here):
//   x' = x + sum Q A Dx cos(theta),  y = sum A sin(theta),  z' = z + sum Q A Dz cos(theta).
#include "gerstner_limits.glsl"

uniform int uGerstnerCount;                          // waves in use, 0..GERSTNER_MAX_WAVES
uniform vec2 uGerstnerDirection[GERSTNER_MAX_WAVES];  // unit direction of travel (x, z)
uniform float uGerstnerWaveNumber[GERSTNER_MAX_WAVES]; // k = 2 pi / wavelength, rad per unit
uniform float uGerstnerAmplitude[GERSTNER_MAX_WAVES];  // A, world units
uniform float uGerstnerSteepness[GERSTNER_MAX_WAVES];  // Q in [0, 1]
uniform float uGerstnerPhase[GERSTNER_MAX_WAVES];      // phase - w t at this frame, radians

// xz: the vertex's rest-plane position (world x, z). position: the displaced point relative to
// the rest plane y = 0 (add the water level). normal: the exact unit normal dP/dz x dP/dx.
// jacobian: the determinant of the horizontal displacement's Jacobian, 1 on still water and
// falling toward 0 where sharp crests bunch the surface together (where foam gathers).
void gerstnerEvaluate(vec2 xz, out vec3 position, out vec3 normal, out float jacobian) {
    vec3 displacement = vec3(0.0);
    float sumXX = 0.0; // sum Q A k Dx Dx sin
    float sumXZ = 0.0; // sum Q A k Dx Dz sin
    float sumZZ = 0.0; // sum Q A k Dz Dz sin
    vec2 slope = vec2(0.0); // sum A k D cos = (dy/dx, dy/dz)
    for (int wave = 0; wave < uGerstnerCount; ++wave) {
        // The mask changes nothing (the count is at most GERSTNER_MAX_WAVES, a power of two) but
        // hides the arrays' size from Mesa's loop analysis, which takes it for the trip count and
        // unrolls the loop GERSTNER_MAX_WAVES times: 0.11 s of llvmpipe's compile of the water,
        // for a loop whose count is a uniform and gains nothing by being unrolled.
        int i = wave & (GERSTNER_MAX_WAVES - 1);
        vec2 d = uGerstnerDirection[i];
        float k = uGerstnerWaveNumber[i];
        float a = uGerstnerAmplitude[i];
        float qa = uGerstnerSteepness[i] * a;
        float theta = (k * d.x) * xz.x + (k * d.y) * xz.y + uGerstnerPhase[i];
        float s = sin(theta);
        float c = cos(theta);
        displacement += vec3(qa * d.x * c, a * s, qa * d.y * c);
        sumXX += qa * k * d.x * d.x * s;
        sumXZ += qa * k * d.x * d.y * s;
        sumZZ += qa * k * d.y * d.y * s;
        slope += (a * k) * d * c;
    }
    position = vec3(xz.x, 0.0, xz.y) + displacement;
    vec3 tangentX = vec3(1.0 - sumXX, slope.x, -sumXZ); // dP/dx
    vec3 tangentZ = vec3(-sumXZ, slope.y, 1.0 - sumZZ); // dP/dz
    vec3 n = cross(tangentZ, tangentX);
    // A folded surface (sum Q k A > 1) can make n vanish; the floor keeps it finite, as on the CPU.
    normal = n * inversesqrt(max(dot(n, n), 1e-30));
    jacobian = (1.0 - sumXX) * (1.0 - sumZZ) - sumXZ * sumXZ;
}

void gerstnerEvaluate(vec2 xz, out vec3 position, out vec3 normal) {
    float jacobian;
    gerstnerEvaluate(xz, position, normal, jacobian);
}
