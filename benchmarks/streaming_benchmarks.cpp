// A flight over a DEM, in memory and streamed, in one binary: 1800 frames (30 s at 60 fps) at
// 500 m/s 1.5 km above the ground, 800x600, every default feature on, each frame fenced with
// glFinish. The counters are the frames' median and 95th percentile; their ratio streamed / in
// memory is the streaming's cost (docs/streaming.md). The DEM is a 4097^2 Int16 GeoTIFF with
// overviews, written once per run; TERRAIN_STREAMING_DEM names another for the streamed flight
// (a 32769^2 one from terrain-make-dem, say), the in-memory one keeps the 4097^2.

#include <terrain/HeadlessContext.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/Scene.hpp>
#include <terrain/Terrain.hpp>

#include <benchmark/benchmark.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <vector>

namespace {

using namespace terrain;
namespace fs = std::filesystem;

constexpr int kSize = 4097;
constexpr double kPixel = 30.0;

// The 4097^2 DEM: the island in whole metres, 1200 m of relief, tiled, deflated, overviews.
struct FlightDem {
    fs::path dir = fs::current_path() / ("terrain-flight-benchmark-" + std::to_string(::getpid()));
    fs::path path = dir / "dem.tif";

    FlightDem() {
        fs::create_directories(dir);
        const Heightfield island = generateIsland({.seed = 1, .width = kSize});
        std::vector<float> metres(island.heights().begin(), island.heights().end());
        for (float& h : metres) {
            h = std::round((h + 1.0f) * (1200.0f / 3.6f));
        }
        GDALAllRegister();
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        const char* options[] = {"TILED=YES",        "BLOCKXSIZE=256", "BLOCKYSIZE=256",
                                 "COMPRESS=DEFLATE", "PREDICTOR=2",    nullptr};
        GDALDataset* ds =
            gtiff->Create(path.c_str(), kSize, kSize, 1, GDT_Int16, const_cast<char**>(options));
        double gt[6] = {500000.0, kPixel, 0.0, 5000000.0, 0.0, -kPixel};
        ds->SetGeoTransform(gt);
        OGRSpatialReference utm;
        utm.importFromEPSG(32632);
        ds->SetSpatialRef(&utm);
        int levels[] = {2, 4, 8, 16};
        const bool ok =
            ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, kSize, kSize, metres.data(), kSize,
                                           kSize, GDT_Float32, 0, 0, nullptr) == CE_None &&
            ds->BuildOverviews("AVERAGE", 4, levels, 0, nullptr, nullptr, nullptr) == CE_None;
        GDALClose(ds);
        if (!ok) {
            std::abort();
        }
    }
    ~FlightDem() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

const fs::path& flightDem() {
    static FlightDem dem;
    return dem.path;
}

GlContext& flightContext() {
    static std::unique_ptr<GlContext> ctx = createHeadlessContext({.width = 800, .height = 600});
    return *ctx;
}

void flight(benchmark::State& state, bool streamed) {
    SceneDesc desc;
    desc.terrain.heightmap = flightDem();
    if (const char* other = std::getenv("TERRAIN_STREAMING_DEM"); streamed && other && *other) {
        desc.terrain.heightmap = other;
    }
    desc.terrain.streaming.enabled = streamed;
    GlContext& context = flightContext();
    Scene scene(context, desc);
    Camera camera(scene.desc().cameraDesc());
    const Heightfield& ground = scene.terrain().heightfield();
    // From a fifth of the way in from the west edge, east, 1.5 km above the highest ground.
    glm::vec3 eye{ground.worldMin().x + 0.2f * ground.worldWidth(), ground.maxHeight() + 1500.0f,
                  0.0f};
    const float step = 500.0f / 60.0f; // 500 m/s at 60 frames a second
    std::vector<double> ms;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        camera.setPose(eye, 0.0f, -15.0f);
        scene.render(camera);
        context.finish();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(seconds);
        ms.push_back(seconds * 1000.0);
        eye.x += step;
    }
    std::sort(ms.begin(), ms.end());
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["p95_ms"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
    if (streamed) {
        const TerrainStreamingStats s = scene.terrain().streamingStats();
        state.counters["tiles_loaded"] = double(s.cpu.loaded);
        state.counters["coarser_frames"] = double(s.coarserFrames);
        state.counters["gpu_mb"] = double(s.gpuBytes) / 1048576.0;
        state.counters["cpu_mb"] = double(s.cpu.residentBytes) / 1048576.0;
    }
}

void BM_FlightInMemory(benchmark::State& state) {
    flight(state, false);
}
void BM_FlightStreamed(benchmark::State& state) {
    flight(state, true);
}

BENCHMARK(BM_FlightInMemory)->Iterations(1800)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlightStreamed)->Iterations(1800)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
