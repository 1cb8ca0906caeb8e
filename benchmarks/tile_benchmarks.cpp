// Tiled export: a whole pyramid of a georeferenced 8193^2 DEM (3D Tiles and quantized-mesh) on
// one thread and on all of them, reported as tiles per second and bytes per triangle; and one
// 257^2 tile meshed at a given error, whose triangle count and time scripts/tile-benchmarks.sh
// sets beside the npm @mapbox/martini RTIN mesher's on the same heights. The DEM is made once per
// run (the island at that size, 30 m samples in UTM 32N).

#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TileExport.hpp>

#include "export/TileGrid.hpp"
#include "export/TileMesher.hpp"
#include "export/TileScheme.hpp"

#include <benchmark/benchmark.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <unistd.h>

namespace {

using namespace terrain;
namespace fs = std::filesystem;

struct Scratch {
    fs::path dir = fs::current_path() / ("terrain-tile-benchmark-" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

Scratch& scratch() {
    static Scratch s;
    return s;
}

// The island at `size` samples, 0..1200 m, as a float GeoTIFF with 30 m pixels, loaded back.
const Heightfield& demOfSize(int size) {
    static std::map<int, Heightfield> cache;
    auto found = cache.find(size);
    if (found != cache.end()) {
        return found->second;
    }
    const Heightfield island = generateIsland({.seed = 1, .width = size});
    std::vector<float> metres(island.heights().begin(), island.heights().end());
    const float lo = island.minHeight();
    const float hi = island.maxHeight();
    for (float& h : metres) {
        h = (h - lo) / (hi - lo) * 1200.0f;
    }
    const fs::path path = scratch().dir / ("dem-" + std::to_string(size) + ".tif");
    GDALAllRegister();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    const char* options[] = {"TILED=YES", nullptr};
    GDALDataset* ds =
        gtiff->Create(path.c_str(), size, size, 1, GDT_Float32, const_cast<char**>(options));
    double gt[6] = {400000.0, 30.0, 0.0, 5100000.0, 0.0, -30.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference utm;
    utm.importFromEPSG(32632);
    ds->SetSpatialRef(&utm);
    const CPLErr status = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, size, size, metres.data(),
                                                         size, size, GDT_Float32, 0, 0, nullptr);
    GDALClose(ds);
    if (status != CE_None) {
        std::abort();
    }
    return cache.emplace(size, Heightfield::load(path)).first->second;
}

void pyramid(benchmark::State& state, TileExportDesc::Format format) {
    const Heightfield& field = demOfSize(int(state.range(0)));
    TileExportDesc desc;
    desc.format = format;
    desc.threads = int(state.range(1));
    const fs::path out = scratch().dir / "pyramid";
    TileExportStats stats;
    for (auto _ : state) {
        fs::remove_all(out);
        stats = exportTiles(out, field, desc);
    }
    state.counters["tiles"] = double(stats.tiles);
    state.counters["tiles_per_s"] =
        benchmark::Counter(double(stats.tiles), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["bytes_per_triangle"] = double(stats.bytes) / double(stats.triangles);
    state.counters["triangles"] = double(stats.triangles);
    state.counters["threads"] = double(desc.threads);
}

void BM_TilePyramid3dTiles(benchmark::State& state) {
    pyramid(state, TileExportDesc::Format::ThreeDTiles);
}
void BM_TilePyramidQuantizedMesh(benchmark::State& state) {
    pyramid(state, TileExportDesc::Format::QuantizedMesh);
}

void pyramidArguments(benchmark::internal::Benchmark* b) {
    const int all = int(std::max(1u, std::thread::hardware_concurrency()));
    b->Args({8193, 1})->Args({8193, all})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}
BENCHMARK(BM_TilePyramid3dTiles)->Apply(pyramidArguments);
BENCHMARK(BM_TilePyramidQuantizedMesh)->Apply(pyramidArguments);

// One 257^2 tile at full resolution (256 cells of one sample each, north-east of the DEM's centre,
// over the island's slopes),
// meshed at range(0) / 100 metres of error. TERRAIN_TILE_HEIGHTS=FILE also writes the tile's
// heights there (257^2 little-endian floats, row 0 north) for the martini comparison.
void BM_TileMesh257(benchmark::State& state) {
    const Heightfield& field = demOfSize(2049);
    const auto scheme = detail::TileScheme::localFrame(field, detail::SampleRegion::whole(field));
    const detail::SchemeRect root = scheme->rootRect();
    // 256 cells of one sample each, the south-west corner at the centre sample.
    const double cell = root.width() / double(field.width() - 1);
    const double cx = 0.5 * (root.west + root.east);
    const double cy = 0.5 * (root.south + root.north);
    const detail::SchemeRect rect{cx, cy, cx + 256.0 * cell, cy + 256.0 * cell};
    detail::TileGrid grid;
    detail::sampleTileGrid(*scheme, field, rect, 256, grid);
    if (const char* path = std::getenv("TERRAIN_TILE_HEIGHTS")) {
        std::vector<float> heights(grid.height.begin(), grid.height.end());
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(heights.data()),
                   std::streamsize(heights.size() * sizeof(float)));
    }
    const double error = double(state.range(0)) / 100.0;
    detail::TileMesh mesh;
    for (auto _ : state) {
        detail::meshTile(grid, *scheme, field, {error, false}, mesh);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.counters["triangles"] = double(mesh.indices.size() / 3);
    state.counters["vertices"] = double(mesh.output.size());
    state.counters["max_error_m"] = error;
    state.counters["measured_error_m"] = mesh.measuredError;
}
BENCHMARK(BM_TileMesh257)->Arg(100)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);

} // namespace
