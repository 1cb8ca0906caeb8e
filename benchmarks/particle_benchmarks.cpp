#include <terrain/FogSimulation.hpp>
#include <terrain/RainSimulation.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

constexpr float kFrame = 1.0f / 60.0f;

// One 60 Hz frame of rain for N drops over water (the reference's setup, N scaled up). The camera
// drifts so respawns land in new places, as when flying.
void rainUpdate(benchmark::State& state) {
    const auto count = static_cast<int>(state.range(0));
    glm::vec3 camera{-3.0f, 3.0f, -3.0f};
    terrain::RainSimulation rain(terrain::RainDesc{.count = count}, camera);
    for (auto _ : state) {
        camera.x += 0.01f;
        rain.update(kFrame, camera);
        benchmark::DoNotOptimize(rain.instances().data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * count);
    state.counters["respawns/frame"] = benchmark::Counter(static_cast<double>(rain.respawnCount()) /
                                                          static_cast<double>(state.iterations()));
}
BENCHMARK(rainUpdate)
    ->Name("Rain/update")
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMicrosecond);

// The same with a ground-height query (a smooth analytic hill field standing in for the terrain),
// which only respawns pay for: about count * frame / 5 s drops per frame.
void rainUpdateWithGround(benchmark::State& state) {
    const auto count = static_cast<int>(state.range(0));
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    terrain::RainSimulation rain(terrain::RainDesc{.count = count}, camera, [](float x, float z) {
        return 1.0f + 2.0f * std::sin(0.3f * x) * std::cos(0.3f * z);
    });
    for (auto _ : state) {
        rain.update(kFrame, camera);
        benchmark::DoNotOptimize(rain.instances().data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * count);
}
BENCHMARK(rainUpdateWithGround)
    ->Name("Rain/updateWithGround")
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMicrosecond);

// One 60 Hz frame of fog at the reference's maximum of 2000 alive (a spawn rate high enough to
// keep it full, prewarmed).
void fogUpdateFull(benchmark::State& state) {
    const glm::vec3 camera{-3.0f, 3.0f, -3.0f};
    terrain::FogSimulation fog(terrain::FogDesc{.spawnRate = 200.0f, .prewarm = true}, camera);
    for (auto _ : state) {
        fog.update(kFrame, camera);
        benchmark::DoNotOptimize(fog.instances().data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fog.aliveCount()));
    state.counters["alive"] = static_cast<double>(fog.aliveCount());
}
BENCHMARK(fogUpdateFull)->Name("Fog/updateAtMaxAlive")->Unit(benchmark::kMicrosecond);

} // namespace
