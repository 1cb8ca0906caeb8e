// glTF export of the island at 1025^2 and 4097^2: plain, quantized and meshopt-compressed
// (quantized + EXT_meshopt_compression); seconds per export and bytes per terrain vertex
// (indices, JSON and texture included). Written to a folder on the build's disk as by default
// (no flush: the files end in the page cache and are renamed into place), to the same disk with
// the flush of every file before its rename (syncToDisk = true: the disk's write speed counts),
// and to /dev/shm when it exists (tmpfs: the library's own cost).
//
// Plain and quantized exports stream their chunks (built while the file is written, into a few
// reused buffers); the *BuiltFirst rows are the baseline that builds every chunk before writing,
// as the library did before and still does for compressed or simplified exports. Every
// iteration starts with the heap trimmed (malloc_trim), as a fresh terrain-export process would:
// otherwise a later iteration reuses the pages an earlier one faulted in.

#include <terrain/GltfExport.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>

#include "export/GltfChunkStream.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <malloc.h>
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

enum class Variant { Plain, Quantized, Compressed };
enum class Target { Disk, DiskSynced, Tmpfs };
enum class Build { Streamed, AllFirst };

// tmpfs, or the working directory (run from the build tree: the disk a user's export hits).
fs::path folderFor(Target target) {
    const fs::path dir = (target == Target::Tmpfs ? fs::path("/dev/shm") : fs::current_path()) /
                         ("terrain-export-benchmark-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

void exportIsland(benchmark::State& state, Variant variant, Target target, Build build) {
    const int size = int(state.range(0));
    if (target == Target::Tmpfs && !fs::is_directory("/dev/shm")) {
        state.SkipWithError("/dev/shm not available");
        return;
    }
    const TerrainMesh& mesh = meshOfSize(size);
    const fs::path dir = folderFor(target);
    const fs::path out = dir / "island.glb";
    GltfExportDesc desc;
    desc.quantize = variant != Variant::Plain;
    desc.compression = variant == Variant::Compressed ? GltfExportDesc::Compression::Meshopt
                                                      : GltfExportDesc::Compression::None;
    desc.syncToDisk = target == Target::DiskSynced;
    GltfExportStats stats;
    detail::setGltfStreaming(build == Build::Streamed);
    for (auto _ : state) {
        state.PauseTiming();
        ::malloc_trim(0);
        state.ResumeTiming();
        stats = exportGltf(out, mesh, desc);
        benchmark::DoNotOptimize(stats.bytes);
    }
    detail::setGltfStreaming(true);
    fs::remove_all(dir);
    state.counters["vertices"] = double(stats.terrainVertices);
    state.counters["triangles"] = double(stats.terrainTriangles);
    state.counters["MB"] = double(stats.bytes) / 1e6;
    state.counters["bytes_per_vertex"] = double(stats.bytes) / double(stats.terrainVertices);
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(stats.bytes));
}

// Registered by name from one table; the order is the order they run in (docs/ quotes them).
struct ExportCase {
    const char* name;
    Variant variant;
    Target target;
    Build build;
};
constexpr ExportCase kExportCases[] = {
    {"BM_ExportGlbDisk", Variant::Plain, Target::Disk, Build::Streamed},
    {"BM_ExportGlbDiskSynced", Variant::Plain, Target::DiskSynced, Build::Streamed},
    {"BM_ExportGlbTmpfs", Variant::Plain, Target::Tmpfs, Build::Streamed},
    {"BM_ExportGlbDiskBuiltFirst", Variant::Plain, Target::Disk, Build::AllFirst},
    {"BM_ExportGlbTmpfsBuiltFirst", Variant::Plain, Target::Tmpfs, Build::AllFirst},
    {"BM_ExportGlbQuantizedDisk", Variant::Quantized, Target::Disk, Build::Streamed},
    {"BM_ExportGlbQuantizedDiskSynced", Variant::Quantized, Target::DiskSynced, Build::Streamed},
    {"BM_ExportGlbQuantizedTmpfs", Variant::Quantized, Target::Tmpfs, Build::Streamed},
    {"BM_ExportGlbQuantizedTmpfsBuiltFirst", Variant::Quantized, Target::Tmpfs, Build::AllFirst},
    // Compressed chunks are always built first: their sizes are known only then.
    {"BM_ExportGlbCompressedDisk", Variant::Compressed, Target::Disk, Build::AllFirst},
    {"BM_ExportGlbCompressedDiskSynced", Variant::Compressed, Target::DiskSynced, Build::AllFirst},
    {"BM_ExportGlbCompressedTmpfs", Variant::Compressed, Target::Tmpfs, Build::AllFirst},
};

[[maybe_unused]] const bool kRegistered = [] {
    for (const ExportCase& c : kExportCases) {
        benchmark::RegisterBenchmark(
            c.name,
            [c](benchmark::State& state) { exportIsland(state, c.variant, c.target, c.build); })
            ->Arg(1025)
            ->Arg(4097)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(3);
    }
    return true;
}();

} // namespace
