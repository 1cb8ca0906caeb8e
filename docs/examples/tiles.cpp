// Tiled export without GL: the island as a 3D Tiles pyramid in a local frame (a plain image has
// no place on the globe), and the same call sharded into two runs.

#include "ExampleCheck.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/TileExport.hpp>
#include <terrain/TileExportDesc.hpp>
#include <terrain/TileExportStats.hpp>

#include <cstdio>
#include <filesystem>

int main() {
    // [export-tiles]
    terrain::SceneDesc scene;
    scene.terrain.island.width = 513;
    const terrain::Heightfield field = terrain::generateIsland(scene.terrain.island);

    terrain::TileExportDesc desc;
    desc.scene = scene.fittedTo(field); // the water level for the water content
    desc.format = terrain::TileExportDesc::Format::ThreeDTiles;
    desc.water = true;
    const terrain::TileExportStats stats = terrain::exportTiles("island-tiles", field, desc);
    std::printf("%zu tiles, levels 0..%d, %zu triangles, %zu bytes\n", stats.tiles, stats.maxLevel,
                stats.triangles, stats.bytes);
    for (int level = 0; level <= stats.maxLevel; ++level) {
        std::printf("level %d: error %.4f measured, %.4f announced\n", level,
                    stats.measuredError[level], stats.announcedError[level]);
    }
    // [export-tiles]
    example::check(stats.wroteIndex && std::filesystem::exists("island-tiles/tileset.json"),
                   "tileset.json is written last");
    example::check(stats.maxLevel == 1 && stats.tiles == 5, "513 samples make levels 0 and 1");
    for (int level = 0; level <= stats.maxLevel; ++level) {
        example::check(stats.measuredError[level] <= stats.announcedError[level],
                       "every level stays within the error it announces");
    }

    // [export-tiles-sharded]
    // Two runs (on two machines, or by GNU parallel) write one pyramid between them; the one
    // that finds every tile in place writes the index.
    desc.shardCount = 2;
    for (int shard = 0; shard < 2; ++shard) {
        desc.shardIndex = shard;
        terrain::exportTiles("island-sharded", field, desc);
    }
    // [export-tiles-sharded]
    example::check(std::filesystem::exists("island-sharded/tileset.json"),
                   "the second shard wrote the index");
    return 0;
}
