#pragma once

#include <cstddef>
#include <cstdint>

namespace terrain {

// Counters of a HeightTileCache since it was made, and what it holds now.
struct HeightTileCacheStats {
    // Tiles queued for reading (a request for a tile neither resident nor already queued).
    std::uint64_t requested = 0;
    // Tiles read and kept.
    std::uint64_t loaded = 0;
    // Tiles dropped to stay within the budget.
    std::uint64_t evicted = 0;
    // Tiles whose read failed (each is logged once per cache at most, and never retried).
    std::uint64_t failed = 0;
    // Tiles read but not kept: the budget was full of tiles in use this frame.
    std::uint64_t discarded = 0;
    // Queued requests dropped because no frame asked for them again before a worker got to them.
    std::uint64_t stale = 0;
    // Bytes and tiles held now, and of those the coarsest levels' (never evicted).
    std::size_t residentBytes = 0;
    std::size_t residentTiles = 0;
    std::size_t pinnedBytes = 0;
    // Requests waiting for a worker, and reads in flight.
    std::size_t queued = 0;
    std::size_t reading = 0;
};

} // namespace terrain
