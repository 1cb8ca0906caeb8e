#pragma once

#include <cstddef>

namespace terrain {

// Budget and workers of a HeightTileCache.
struct HeightTileCacheDesc {
    // Most bytes of tiles held in memory (HeightTile::bytes), the coarsest levels included
    // (terrain.streaming.cpuBytes; default 256 MiB).
    std::size_t cpuBytes = std::size_t(256) << 20;
    // Worker threads reading tiles (default 0 -> 2, or 1 on a one-core machine): tile reads are
    // decompression and I/O, which a couple of threads keep ahead of a flying camera.
    int threads = 0;
    // The coarsest levels, read before the cache is ready and never evicted, so that every
    // place has some tile to draw (default 2: the top tile and its four children at most).
    int residentLevels = 2;

    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
