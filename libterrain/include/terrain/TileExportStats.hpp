#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace terrain {

// What exportTiles wrote (this shard's share when sharded).
struct TileExportStats {
    // Levels 0..maxLevel were cut; finestLevel is the one whose tiles match the source's samples.
    int maxLevel = 0;
    int finestLevel = 0;
    // Tiles with content written by this run (tiles wholly over holes or outside the data have
    // none and are not written).
    std::size_t tiles = 0;
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    // Hole (nodata) samples of the source's region; unknown for a tile source, whose every
    // sample is never read.
    std::optional<std::size_t> holeSamples;
    // Per level: the geometric error announced for it, and the largest error measured against
    // the source samples over its tiles (metres, vertical).
    std::vector<double> announcedError;
    std::vector<double> measuredError;
    // Bytes of the files this run wrote, index files included.
    std::size_t bytes = 0;
    // True when this run wrote the index files (tileset.json and subtrees, or layer.json).
    bool wroteIndex = false;
    double seconds = 0.0;
};

} // namespace terrain
