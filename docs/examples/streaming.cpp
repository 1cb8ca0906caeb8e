// Height tiles: a raster read a tile at a time at levels of detail, held in memory under a byte
// budget by a cache whose workers read what a renderer asks for.

#include "ExampleCheck.hpp"

#include <terrain/HeightTileCache.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/IslandDesc.hpp>

#include <cmath>
#include <fstream>

namespace {

// An ESRI ASCII grid of 65 x 65 samples, 30 m cells: a gentle slope GDAL reads.
void writeSlope(const char* path) {
    std::ofstream out(path);
    out << "ncols 65\nnrows 65\nxllcorner 500000\nyllcorner 4100000\ncellsize 30\n";
    for (int i = 0; i < 65; ++i) {
        for (int j = 0; j < 65; ++j) {
            out << 100 + j << (j < 64 ? " " : "\n");
        }
    }
}

} // namespace

int main() {
    writeSlope("slope.asc");
    // [streaming]
    // Tiles of 16 quads: level 0 holds the samples, each level up every other one.
    const std::shared_ptr<const terrain::HeightTileSource> source =
        terrain::HeightTileSource::open("slope.asc", {}, 16);
    const terrain::HeightTileSourceInfo& info = source->info();
    // info.levels == 3: 4 x 4 tiles at level 0, 2 x 2 at level 1, one over everything at level 2.

    // Read directly (any thread): 19 x 19 samples, its 17 x 17 grid points and an apron.
    const terrain::HeightTile tile = source->read({.level = 0, .x = 1, .z = 0});
    const float west = tile.at(1, 1); // sample (column 16, row 0): 116 m

    // Or through a cache: the coarsest two levels are read now and stay; the rest is read on
    // worker threads when asked for, within 64 MiB.
    terrain::HeightTileCache cache(source, {.cpuBytes = std::size_t(64) << 20});
    cache.beginFrame();
    const auto stand_in = cache.nearestResident({0, 3, 3});       // its level-1 ancestor
    const auto now = cache.request({0, 3, 3}, /*priority*/ 1.0f); // nullptr: queued
    cache.waitIdle();
    const auto later = cache.request({0, 3, 3}, 1.0f);         // resident now
    const terrain::HeightTileCacheStats stats = cache.stats(); // requested 1, loaded 1

    // The island made a tile at a time, at sizes no heightfield in memory could hold.
    const auto island = terrain::HeightTileSource::island({.width = 200001});
    // [streaming]
    example::check(info.width == 65 && info.levels == 3 && info.tilesX(0) == 4,
                   "the tiling of a 65^2 raster in 16-quad tiles");
    example::check(tile.samples == 19 && west == 116.0f, "a tile's grid points are samples");
    // The stand-in is asked for before the request: once queued, a worker may read the tile
    // before the next line runs, and nearestResident would rightly return the tile itself.
    example::check(now == nullptr && stand_in && stand_in->key.level == 1,
                   "a tile not yet read has a resident ancestor");
    example::check(later && later->key.level == 0 && stats.requested == 1 && stats.loaded == 1,
                   "the cache read it once");
    example::check(island->info().levels == 12, "an island of 200001^2 samples in 12 levels");
    return 0;
}
