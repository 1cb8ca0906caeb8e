#pragma once

#include <glm/vec2.hpp>

#include <string_view>

namespace terrain {

// Standard gravity in m/s^2, used by the deep-water dispersion relation w = sqrt(g k).
inline constexpr float kGravity = 9.81f;

// One Gerstner (trochoidal) wave. With phase theta = k (D . (x, z)) - w t + phase, a point (x, z)
// of the rest plane moves to
//   x' = x + Q A Dx cos(theta),  y = A sin(theta),  z' = z + Q A Dz cos(theta).
// Q = 1 is the true trochoid of the reference engine (docs/waves.md). Lengths are world units
// (metres for the dispersion relation), times seconds, angles radians.
struct GerstnerWave {
    glm::vec2 direction{1.0f, 0.0f}; // unit direction of travel (x, z); default (1, 0)
    float wavelength = 20.0f;        // crest-to-crest distance, world units, > 0; default 20
    float amplitude = 0.0f;          // crest height above rest, world units, >= 0; default 0
    float steepness = 1.0f;          // Q in [0, 1]: horizontal/vertical motion ratio; default 1
    float angularFrequency = 1.0f;   // w in rad/s, >= 0, unused when deepWater; default 1
    bool deepWater = false;          // true: w = sqrt(kGravity * k) instead; default false
    float phase = 0.0f;              // phase offset in radians; default 0

    // Wave number k = 2 pi / wavelength, rad per world unit.
    float waveNumber() const;
    // The angular frequency in use, rad/s: sqrt(kGravity k) when deepWater, else angularFrequency.
    float omega() const;
    // Phase speed w / k in world units per second.
    float phaseSpeed() const;
    // phase - omega() * time, reduced to [-pi, pi] in double precision, so that the float
    // argument of sin/cos stays accurate however long the program runs. Radians.
    float phaseAt(double time) const;

    // Throws Error naming `name`.field and the allowed range when a field is invalid.
    void validate(std::string_view name = "GerstnerWave") const;
};

} // namespace terrain
