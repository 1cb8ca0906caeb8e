// Gerstner waves on the CPU: one wave, a sum of waves, a whole grid.

#include "ExampleCheck.hpp"

#include <terrain/GerstnerGrid.hpp>
#include <terrain/GerstnerGridOutput.hpp>
#include <terrain/GerstnerSample.hpp>
#include <terrain/GerstnerWave.hpp>
#include <terrain/GerstnerWaves.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    // [gerstner-wave]
    // A 40-unit swell along +x whose speed follows deep-water dispersion (w = sqrt(g k)).
    const terrain::GerstnerWave swell{.direction = {1.0f, 0.0f},
                                      .wavelength = 40.0f,
                                      .amplitude = 0.5f,
                                      .steepness = 0.6f,
                                      .deepWater = true};
    std::printf("k %.4f rad/unit, w %.4f rad/s, speed %.2f units/s\n", double(swell.waveNumber()),
                double(swell.omega()), double(swell.phaseSpeed()));
    // [gerstner-wave]
    example::check(std::abs(swell.phaseSpeed() -
                            std::sqrt(terrain::kGravity * 40.0f / (2.0f * 3.14159265f))) < 1e-3f,
                   "deep-water phase speed is sqrt(g L / 2 pi)");

    // [gerstner-waves]
    terrain::GerstnerWaves sea = terrain::GerstnerWaves::referencePreset(0.2f); // two waves
    sea.waves.push_back(swell); // at most terrain::kMaxGerstnerWaves
    sea.validate();             // throws terrain::Error naming waves[i].field
    const terrain::GerstnerSample s = sea.evaluate(3.0f, 4.0f, 12.5); // at (x, z), t = 12.5 s
    // s.position: where the rest point (3, 0, 4) moved; s.normal: the exact surface normal.
    // [gerstner-waves]
    example::check(sea.waves.size() == 3, "the preset has two waves, plus the swell");
    example::check(std::abs(glm::length(s.normal) - 1.0f) < 1e-5f, "the normal is unit length");

    // [gerstner-grid]
    // A 9 x 9 vertex grid over 16 x 16 units around the origin, at the water level -1.
    const terrain::GerstnerGrid grid{.gridSize = 8, .extent = 16.0f, .level = -1.0f};
    std::vector<float> x(grid.vertexCount()), y(grid.vertexCount()), z(grid.vertexCount());
    std::vector<float> nx(grid.vertexCount()), ny(grid.vertexCount()), nz(grid.vertexCount());
    sea.evaluateGrid(grid, 12.5, {x, y, z, nx, ny, nz}); // vertex (i, j) at index j * 9 + i

    sea.stepAmplitude(-1); // the demo's '-' key: every amplitude - kWaveAmplitudeStep, >= 0
    // [gerstner-grid]
    terrain::GerstnerWaves before = terrain::GerstnerWaves::referencePreset(0.2f);
    before.waves.push_back(swell);
    const terrain::GerstnerSample first = before.evaluate(-8.0f, -8.0f, 12.5);
    example::check(grid.vertexCount() == 81, "(gridSize + 1)^2 vertices");
    example::check(std::abs(y[0] - (first.position.y - 1.0f)) < 1e-4f &&
                       std::abs(x[0] - first.position.x) < 1e-4f,
                   "evaluateGrid agrees with evaluate at vertex (0, 0), plus the level");
    example::check(std::abs(sea.waves[0].amplitude - 0.1f) < 1e-6f &&
                       std::abs(sea.waves[2].amplitude - 0.4f) < 1e-6f,
                   "stepAmplitude(-1) lowers every amplitude by 0.1");
    return 0;
}
