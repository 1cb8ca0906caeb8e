// Reading height tiles from a file: the same 4097^2 Int16 GeoTIFF (tiled 256^2, deflated, as
// terrain-make-dem writes it) with and without overviews, read by HeightTileSource at a fine and
// at coarse levels, in one binary. With overviews a coarse tile reads about as many pixels as a
// fine one; without them it reads 2^level times as many along each axis. Each iteration opens the
// source and reads 16 tiles in the middle of the level (4 x 4, or all of them when the level has
// fewer), so GDAL's block cache starts empty for the file as a fresh process's would.

#include <terrain/HeightTileSource.hpp>
#include <terrain/IslandGenerator.hpp>

#include <benchmark/benchmark.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <filesystem>
#include <unistd.h>

namespace {

using namespace terrain;
namespace fs = std::filesystem;

constexpr int kSize = 4097;

struct TileFiles {
    fs::path dir = fs::current_path() / ("terrain-tile-benchmark-" + std::to_string(::getpid()));
    fs::path plain = dir / "dem.tif";
    fs::path overviews = dir / "dem-overviews.tif";

    TileFiles() {
        fs::create_directories(dir);
        const Heightfield island = generateIsland({.seed = 1, .width = kSize});
        std::vector<float> metres(island.heights().begin(), island.heights().end());
        for (float& h : metres) {
            h = std::round((h + 1.0f) * 400.0f); // whole metres, sea level 0
        }
        GDALAllRegister();
        for (const fs::path& path : {plain, overviews}) {
            GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
            const char* options[] = {"TILED=YES",        "BLOCKXSIZE=256", "BLOCKYSIZE=256",
                                     "COMPRESS=DEFLATE", "PREDICTOR=2",    nullptr};
            GDALDataset* ds = gtiff->Create(path.c_str(), kSize, kSize, 1, GDT_Int16,
                                            const_cast<char**>(options));
            double gt[6] = {500000.0, 30.0, 0.0, 5000000.0, 0.0, -30.0};
            ds->SetGeoTransform(gt);
            OGRSpatialReference utm;
            utm.importFromEPSG(32632);
            ds->SetSpatialRef(&utm);
            bool ok =
                ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, kSize, kSize, metres.data(), kSize,
                                               kSize, GDT_Float32, 0, 0, nullptr) == CE_None;
            if (path == overviews) {
                int levels[] = {2, 4, 8, 16};
                ok = ok && ds->BuildOverviews("AVERAGE", 4, levels, 0, nullptr, nullptr, nullptr) ==
                               CE_None;
            }
            GDALClose(ds);
            if (!ok) {
                std::abort();
            }
        }
    }
    ~TileFiles() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

const TileFiles& files() {
    static TileFiles f;
    return f;
}

void readTiles(benchmark::State& state, bool withOverviews) {
    const int level = int(state.range(0));
    const fs::path& path = withOverviews ? files().overviews : files().plain;
    std::int64_t tiles = 0;
    for (auto _ : state) {
        const auto source = HeightTileSource::open(path, {}, 128);
        const HeightTileSourceInfo& info = source->info();
        const int nx = std::min(4, info.tilesX(level));
        const int nz = std::min(4, info.tilesZ(level));
        const int x0 = (info.tilesX(level) - nx) / 2;
        const int z0 = (info.tilesZ(level) - nz) / 2;
        for (int z = z0; z < z0 + nz; ++z) {
            for (int x = x0; x < x0 + nx; ++x) {
                const HeightTile tile = source->read({level, x, z});
                benchmark::DoNotOptimize(tile.heights.data());
                ++tiles;
            }
        }
    }
    state.SetItemsProcessed(tiles);
}

void BM_ReadHeightTilesWithOverviews(benchmark::State& state) {
    readTiles(state, true);
}
void BM_ReadHeightTilesWithoutOverviews(benchmark::State& state) {
    readTiles(state, false);
}

BENCHMARK(BM_ReadHeightTilesWithOverviews)->Arg(0)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadHeightTilesWithoutOverviews)
    ->Arg(0)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond);

} // namespace
