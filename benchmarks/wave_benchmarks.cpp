// Gerstner wave evaluation: the library's bulk grid path against the reference engine's per-frame
// algorithm, on the same grid and the same waves, in one binary (docs/performance-waves.md).
#include <terrain/GerstnerWaves.hpp>

#include "support/GerstnerTestWaves.hpp"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace {

using terrain::GerstnerGrid;
using terrain::GerstnerWave;
using terrain::GerstnerWaves;

// `count` varied waves, the wave tests' own set (tests/support/GerstnerTestWaves.hpp): the same
// shape of input for both algorithms. Two waves is the reference preset itself.
GerstnerWaves benchmarkWaves(int count) {
    return count == 2 ? GerstnerWaves::referencePreset(1.0f) : terrain::test::makeTestWaves(count);
}

constexpr double kFrameTime = 1.0 / 60.0;

void setCounters(benchmark::State& state, std::int64_t gridVertices, std::int64_t evaluations) {
    const auto frames = double(state.iterations());
    state.counters["vertices/s"] =
        benchmark::Counter(double(gridVertices) * frames, benchmark::Counter::kIsRate);
    state.counters["wave_evals/s"] =
        benchmark::Counter(double(evaluations) * frames, benchmark::Counter::kIsRate);
}

// The library: positions and analytic normals of every grid vertex, structure of arrays.
void BM_GerstnerGrid(benchmark::State& state) {
    const GerstnerGrid grid{.gridSize = int(state.range(0))};
    const GerstnerWaves waves = benchmarkWaves(int(state.range(1)));
    const std::size_t n = grid.vertexCount();
    std::vector<float> x(n), y(n), z(n), nx(n), ny(n), nz(n);
    double t = 0.0;
    for (auto _ : state) {
        waves.evaluateGrid(grid, t, {x, y, z, nx, ny, nz});
        benchmark::DoNotOptimize(x.data());
        benchmark::DoNotOptimize(ny.data());
        benchmark::ClobberMemory();
        t += kFrameTime;
    }
    setCounters(state, std::int64_t(n), std::int64_t(n) * state.range(1));
}

// The reference engine's algorithm, generalised from its two waves to the same wave set: every
// frame a fresh non-indexed mesh (6 vertices per quad) is built with push_back, and each vertex
// evaluates the whole wave function 5 times (itself and 4 neighbours at +-worldStep for central
// difference normals) with std::sin / std::cos.
struct ReferenceWave {
    float k, dx, dz, amplitude, qa, omega;
};

struct ReferenceVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

glm::vec3 referenceWave(const std::vector<ReferenceWave>& waves, float x, float z, float t) {
    glm::vec3 p(x, 0.0f, z);
    for (const ReferenceWave& w : waves) {
        const float theta = w.k * (w.dx * x + w.dz * z) - w.omega * t;
        p.x += w.qa * w.dx * std::cos(theta);
        p.y += w.amplitude * std::sin(theta);
        p.z += w.qa * w.dz * std::cos(theta);
    }
    return p;
}

void BM_ReferenceWaterMesh(benchmark::State& state) {
    const int gridSize = int(state.range(0));
    std::vector<ReferenceWave> waves;
    for (const GerstnerWave& w : benchmarkWaves(int(state.range(1))).waves) {
        waves.push_back({w.waveNumber(), w.direction.x, w.direction.y, w.amplitude,
                         w.steepness * w.amplitude, w.omega()});
    }
    constexpr float kWaterHorizontalScale = 200.0f;
    constexpr float kWaterLevel = -1.0f;
    const float worldStep = 2.0f / float(gridSize);
    const float h = worldStep * kWaterHorizontalScale;
    float t = 0.0f;
    for (auto _ : state) {
        std::vector<ReferenceVertex> vertices;
        auto vertex = [&](int i, int j) {
            const float x = (-1.0f + float(i) * worldStep) * kWaterHorizontalScale;
            const float z = (-1.0f + float(j) * worldStep) * kWaterHorizontalScale;
            glm::vec3 p = referenceWave(waves, x, z, t);
            p.y += kWaterLevel;
            const float dydx =
                (referenceWave(waves, x + h, z, t).y - referenceWave(waves, x - h, z, t).y) /
                (2.0f * h);
            const float dydz =
                (referenceWave(waves, x, z + h, t).y - referenceWave(waves, x, z - h, t).y) /
                (2.0f * h);
            const glm::vec3 normal = glm::normalize(glm::vec3(-dydx, 1.0f, -dydz));
            vertices.push_back({p, normal, glm::vec2(float(i), float(j)) / float(gridSize)});
        };
        for (int j = 0; j < gridSize; ++j) {
            for (int i = 0; i < gridSize; ++i) {
                vertex(i, j);
                vertex(i + 1, j);
                vertex(i, j + 1);
                vertex(i + 1, j);
                vertex(i + 1, j + 1);
                vertex(i, j + 1);
            }
        }
        benchmark::DoNotOptimize(vertices.data());
        benchmark::ClobberMemory();
        t += float(kFrameTime);
    }
    const std::int64_t side = gridSize + 1;
    const std::int64_t quads = std::int64_t(gridSize) * gridSize;
    setCounters(state, side * side, quads * 6 * 5 * state.range(1));
}

void waveArguments(benchmark::internal::Benchmark* b) {
    b->ArgNames({"grid", "waves"});
    for (int grid : {100, 256, 1024}) {
        for (int waves : {1, 2, 4, 8, 16}) {
            b->Args({grid, waves});
        }
    }
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_GerstnerGrid)->Apply(waveArguments);
BENCHMARK(BM_ReferenceWaterMesh)->Apply(waveArguments);

} // namespace
