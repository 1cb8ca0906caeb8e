// glTF export of the island at 1025^2 and 4097^2, plain and quantized: seconds per export and
// bytes per terrain vertex (indices included). Written to a folder on the build's disk (the
// atomic commit fsyncs, so the disk's write speed counts) and to /dev/shm when it exists (tmpfs:
// the library's own cost without the disk flush).

#include <terrain/GltfExport.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <unistd.h>

namespace {

using namespace terrain;
namespace fs = std::filesystem;

// One mesh per size for the whole run. The island is generated at its own size, so the mesh has
// the detail (and the index/vertex statistics) of a real field of that size.
const TerrainMesh& meshOfSize(int size) {
    static std::map<int, std::unique_ptr<TerrainMesh>> cache;
    auto& slot = cache[size];
    if (!slot) {
        const Heightfield field = generateIsland({.seed = 1, .width = size});
        slot = std::make_unique<TerrainMesh>(field);
    }
    return *slot;
}

// tmpfs, or the working directory (run from the build tree: the disk a user's export hits).
fs::path folderFor(bool tmpfs) {
    const fs::path dir = (tmpfs ? fs::path("/dev/shm") : fs::current_path()) /
                         ("terrain-export-benchmark-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

void exportIsland(benchmark::State& state, bool quantize, bool tmpfs) {
    const int size = int(state.range(0));
    if (tmpfs && !fs::is_directory("/dev/shm")) {
        state.SkipWithError("/dev/shm not available");
        return;
    }
    const TerrainMesh& mesh = meshOfSize(size);
    const fs::path dir = folderFor(tmpfs);
    const fs::path out = dir / "island.glb";
    GltfExportStats stats;
    for (auto _ : state) {
        stats = exportGltf(out, mesh, {.quantize = quantize});
        benchmark::DoNotOptimize(stats.bytes);
    }
    fs::remove_all(dir);
    state.counters["vertices"] = double(stats.terrainVertices);
    state.counters["triangles"] = double(stats.terrainTriangles);
    state.counters["MB"] = double(stats.bytes) / 1e6;
    state.counters["bytes_per_vertex"] = double(stats.bytes) / double(stats.terrainVertices);
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(stats.bytes));
}

void BM_ExportGlbDisk(benchmark::State& state) {
    exportIsland(state, false, false);
}
void BM_ExportGlbQuantizedDisk(benchmark::State& state) {
    exportIsland(state, true, false);
}
void BM_ExportGlbTmpfs(benchmark::State& state) {
    exportIsland(state, false, true);
}
void BM_ExportGlbQuantizedTmpfs(benchmark::State& state) {
    exportIsland(state, true, true);
}

BENCHMARK(BM_ExportGlbDisk)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ExportGlbQuantizedDisk)
    ->Arg(1025)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_ExportGlbTmpfs)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ExportGlbQuantizedTmpfs)
    ->Arg(1025)
    ->Arg(4097)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace
