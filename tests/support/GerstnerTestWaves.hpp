#pragma once

#include <terrain/GerstnerWaves.hpp>

#include <cmath>
#include <numbers>

namespace terrain::test {

// A deterministic, varied wave set for the CPU and GL wave tests: spread directions (golden
// angle), wavelengths 8..45, steepness 0.3..1, every other wave deep-water, phases 0.5 apart, and
// sum of k A = 0.6 so the surface never folds (its normal is well defined everywhere).
inline GerstnerWaves makeTestWaves(int count) {
    GerstnerWaves set;
    for (int i = 0; i < count; ++i) {
        const float angle = 0.7f + 2.39996f * float(i);
        const float wavelength = 8.0f + 37.0f * std::fmod(0.618034f * float(i + 1), 1.0f);
        const float k = 2.0f * std::numbers::pi_v<float> / wavelength;
        set.waves.push_back({.direction = {std::cos(angle), std::sin(angle)},
                             .wavelength = wavelength,
                             .amplitude = 0.6f / (k * float(count)),
                             .steepness = 0.3f + 0.7f * std::fmod(0.377f * float(i + 1), 1.0f),
                             .angularFrequency = 0.5f + 0.25f * float(i),
                             .deepWater = (i % 2) == 1,
                             .phase = 0.5f * float(i)});
    }
    return set;
}

} // namespace terrain::test
