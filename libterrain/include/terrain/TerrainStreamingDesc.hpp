#pragma once

#include <cstddef>

namespace terrain {

// Streaming the terrain's heights from disk a tile at a time (docs/streaming.md), for rasters
// bigger than memory: the heights are read by HeightTileSource and kept by a HeightTileCache in
// memory and by a tile cache on the GPU, each under its budget.
struct TerrainStreamingDesc {
    // Stream the heightmap (or the island, made a tile at a time) instead of loading it whole.
    bool enabled = false;
    // Most bytes of height tiles in memory, the coarsest levels included (default 256 MiB).
    std::size_t cpuBytes = std::size_t(256) << 20;
    // Most bytes of height tiles on the GPU (default 64 MiB: 782 tiles of 131^2 floats and as
    // many bytes of hole mask).
    std::size_t gpuBytes = std::size_t(64) << 20;
    // Quads per tile side, a power of two in 16..1024 (0: 128); a multiple of
    // terrain.lodTree.patchSize.
    int tileSize = 0;
    // Threads reading tiles (0: 2).
    int threads = 0;
    // The coarsest levels, kept in memory and on the GPU from the start (1..8).
    int residentLevels = 2;
    // Tiles uploaded to the GPU per frame at most, so that no frame stalls on uploads.
    int uploadsPerFrame = 16;
    // Frames over which a patch whose own tile has just arrived morphs from its parent level's
    // surface (what it drew meanwhile) to its own, instead of popping (0: pop; 0..240). Frames,
    // not seconds, so that a view converges in a known number of frames wherever time stands.
    int fadeFrames = 16;

    // Throws Error naming the field ("terrain.streaming.tileSize: ...").
    void validate() const;
};

} // namespace terrain
