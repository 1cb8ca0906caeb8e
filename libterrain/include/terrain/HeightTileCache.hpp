#pragma once

#include <terrain/HeightTile.hpp>
#include <terrain/HeightTileCacheDesc.hpp>
#include <terrain/HeightTileCacheStats.hpp>
#include <terrain/HeightTileKey.hpp>

#include <memory>

namespace terrain {

class HeightTileSource;

// Height tiles in memory under a byte budget, read on worker threads: a renderer asks each frame
// for the tiles it wants and draws what is resident, never waiting for a read.
//
// - request() returns a resident tile at once, or queues its read and returns nullptr; the
//   workers read queued tiles best priority first. A request not repeated in the frame after
//   it was made is dropped before it is read (the camera has moved on).
// - The coarsest HeightTileCacheDesc::residentLevels levels are read by the constructor and
//   never evicted: nearestResident() always finds a tile.
// - Beyond the budget the least recently requested tile goes, but never one requested in the
//   current frame; a tile that does not fit then is read again when next asked for.
// - A failed read is logged once per cache, counted, and not retried; its place keeps its
//   ancestor.
// Every member is thread-safe; the tiles handed out stay valid while held, evicted or not.
class HeightTileCache {
public:
    // Reads the resident levels (throws Error naming the source when one fails, or
    // LimitExceeded when they alone exceed desc.cpuBytes) and starts the workers.
    explicit HeightTileCache(std::shared_ptr<const HeightTileSource> source,
                             const HeightTileCacheDesc& desc = {});
    // Stops the workers after the reads in flight.
    ~HeightTileCache();
    HeightTileCache(const HeightTileCache&) = delete;
    HeightTileCache& operator=(const HeightTileCache&) = delete;

    const HeightTileSource& source() const;
    const HeightTileCacheDesc& desc() const;

    // Starts a new frame: what is requested from now on counts as in use.
    void beginFrame();
    // The tile when resident (and marks it used); else queues it with `priority` (lower is
    // sooner, e.g. the distance to the eye) unless it failed before, and returns nullptr.
    std::shared_ptr<const HeightTile> request(const HeightTileKey& key, float priority);
    // The tile when resident, without requesting it or marking it used.
    std::shared_ptr<const HeightTile> find(const HeightTileKey& key) const;
    // `key`'s tile or its nearest resident ancestor (never nullptr for a key inside the tiling).
    std::shared_ptr<const HeightTile> nearestResident(const HeightTileKey& key) const;
    // Whether reading `key` failed.
    bool failed(const HeightTileKey& key) const;
    // Blocks until no request is queued and no read is in flight (tests; a converged view).
    void waitIdle() const;

    HeightTileCacheStats stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
