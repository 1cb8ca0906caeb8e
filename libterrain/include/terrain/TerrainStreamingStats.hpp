#pragma once

#include <terrain/HeightTileCacheStats.hpp>

#include <cstddef>
#include <cstdint>

namespace terrain {

// What a streamed Terrain's height tiles did (Terrain::streamingStats; all zero when the terrain
// is not streamed).
struct TerrainStreamingStats {
    bool enabled = false;
    // The streamed field at full resolution (heightfield() is its coarse copy) and its levels.
    int width = 0;
    int height = 0;
    int levels = 0;
    // The tiles in memory: requested, loaded, evicted, failed, and the bytes held.
    HeightTileCacheStats cpu{};
    // The tiles on the GPU: held now (and their bytes), uploaded and evicted so far.
    std::size_t gpuTiles = 0;
    std::size_t gpuBytes = 0;
    std::uint64_t uploaded = 0;
    std::uint64_t gpuEvicted = 0;
    // Frames drawn so far, and of those the ones in which some patch drew from a coarser tile
    // than its level (its own not on the GPU yet); patches that did in the last frame.
    std::uint64_t frames = 0;
    std::uint64_t coarserFrames = 0;
    std::size_t coarserPatches = 0;
    // Patches of the last frame still morphing in from their parent level after their own tile
    // arrived (TerrainStreamingDesc::fadeFrames): a view has converged when this and
    // coarserPatches are 0.
    std::size_t fadingPatches = 0;
};

} // namespace terrain
