#pragma once

#include <terrain/GerstnerGrid.hpp>
#include <terrain/GerstnerGridOutput.hpp>
#include <terrain/GerstnerSample.hpp>
#include <terrain/GerstnerWave.hpp>

#include <vector>

namespace terrain {

// The most waves one GerstnerWaves may hold. shaders/gerstner_limits.glsl defines the same number
// for the GLSL arrays; the library does not compile when the two differ (docs/waves.md).
inline constexpr int kMaxGerstnerWaves = 16;
// Amplitude change per press of the demo's - and + keys, world units.
inline constexpr float kWaveAmplitudeStep = 0.1f;

// A sum of Gerstner waves: displacements add, and the normal is the exact (analytic) normal of
// the summed surface. The same formula as shaders/gerstner.glsl.
struct GerstnerWaves {
    std::vector<GerstnerWave> waves; // at most kMaxGerstnerWaves; default none (flat water)

    // The reference engine's two-directional wave, waves along +x and +z with
    // x' = x + A cos(kx - wt), y = A sin(kx - wt) + A sin(kz - wt), z' = z + A cos(kz - wt),
    // k = 2 pi / 20, w = 1 (waveFreq, waveSpeed), Q = 1. amplitude: waveAmp, default 0.
    static GerstnerWaves referencePreset(float amplitude = 0.0f);

    // Adds steps * kWaveAmplitudeStep to every wave's amplitude, stopping at 0: the reference's
    // wave step (its - and + keys; a viewer maps its keys onto it and Water::setWaves). Stopping
    // at 0 is this step's behaviour, not validation: a negative amplitude set directly is still
    // an error in validate().
    void stepAmplitude(int steps);

    // Throws Error naming waves[i].field (or the wave count) when anything is invalid.
    void validate() const;

    // The surface at rest-plane point (x, z) and time t in seconds (y relative to y = 0).
    // Throws Error when validate() would.
    GerstnerSample evaluate(float x, float z, double time) const;

    // Every vertex of `grid` at time t in seconds into `out` (positions include grid.level).
    // Throws Error, before writing anything, when the waves or the grid are invalid or an output
    // array is shorter than grid.vertexCount(); valid input never throws.
    void evaluateGrid(const GerstnerGrid& grid, double time, const GerstnerGridOutput& out) const;
};

} // namespace terrain
