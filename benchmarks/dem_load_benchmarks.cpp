// Loading a DEM: the same 16-bit samples as a tiled, deflate-compressed GeoTIFF read through GDAL
// and as a 16-bit PNG read through OpenImageIO, both by Heightfield::load, in one binary. The
// files are written once per run (the island at that size, in 5 cm steps) into the working
// directory, and read from the page cache after the first iteration, so the rows compare the
// decoders, not the disk. Each iteration starts with the heap trimmed, as a fresh process would.

#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>
#include <terrain/IslandGenerator.hpp>

#include <benchmark/benchmark.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <filesystem>
#include <malloc.h>
#include <map>
#include <unistd.h>

namespace {

using namespace terrain;
namespace fs = std::filesystem;

struct DemFiles {
    fs::path geotiff;
    fs::path png;
};

// The run's folder of DEMs, removed at exit.
struct Scratch {
    fs::path dir = fs::current_path() / ("terrain-dem-benchmark-" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

// The island at `size` samples as 16-bit steps, written both ways once per run.
const DemFiles& filesOfSize(int size) {
    static Scratch scratch;
    static std::map<int, DemFiles> cache;
    auto found = cache.find(size);
    if (found != cache.end()) {
        return found->second;
    }
    const fs::path& dir = scratch.dir;
    const Heightfield island = generateIsland({.seed = 1, .width = size});
    Image steps(size, size, 1, PixelType::U16);
    auto out = steps.u16();
    for (std::size_t k = 0; k < out.size(); ++k) {
        out[k] = std::uint16_t(std::clamp((island.heights()[k] + 2.4f) / 5.0f, 0.0f, 1.0f) * 65535.0f);
    }
    DemFiles files{dir / ("dem-" + std::to_string(size) + ".tif"),
                   dir / ("dem-" + std::to_string(size) + ".png")};
    steps.save(files.png);
    GDALAllRegister();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    const char* options[] = {"TILED=YES", "COMPRESS=DEFLATE", "PREDICTOR=2", nullptr};
    GDALDataset* ds = gtiff->Create(files.geotiff.c_str(), size, size, 1, GDT_UInt16,
                                    const_cast<char**>(options));
    double gt[6] = {500000.0, 1.0, 0.0, 5000000.0, 0.0, -1.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference utm;
    utm.importFromEPSG(32632);
    ds->SetSpatialRef(&utm);
    const CPLErr status = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, size, size, out.data(),
                                                         size, size, GDT_UInt16, 0, 0, nullptr);
    GDALClose(ds);
    if (status != CE_None) {
        std::abort();
    }
    return cache.emplace(size, files).first->second;
}

void load(benchmark::State& state, bool geotiff) {
    const int size = int(state.range(0));
    const DemFiles& files = filesOfSize(size);
    const fs::path& path = geotiff ? files.geotiff : files.png;
    for (auto _ : state) {
        state.PauseTiming();
        malloc_trim(0);
        state.ResumeTiming();
        const Heightfield field = Heightfield::load(path);
        benchmark::DoNotOptimize(field.maxHeight());
    }
    state.counters["samples/s"] = benchmark::Counter(double(size) * double(size),
                                                     benchmark::Counter::kIsIterationInvariantRate);
    state.counters["file_MB"] = double(fs::file_size(path)) / 1e6;
}

void BM_LoadDemGeoTiffGdal(benchmark::State& state) {
    load(state, true);
}
void BM_LoadDemPng16OpenImageIO(benchmark::State& state) {
    load(state, false);
}

BENCHMARK(BM_LoadDemGeoTiffGdal)->Arg(2049)->Arg(8193)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_LoadDemPng16OpenImageIO)
    ->Arg(2049)
    ->Arg(8193)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace
