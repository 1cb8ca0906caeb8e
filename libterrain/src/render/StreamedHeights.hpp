#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/HeightTileCache.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/TerrainStreamingDesc.hpp>
#include <terrain/TerrainStreamingStats.hpp>

#include "gl/Texture.hpp"

#include <glm/vec2.hpp>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace terrain::detail {

// Where a patch reads its heights: a layer of the GPU tile array and the level of the tile in it
// (the patch's own level, or a coarser ancestor's while its own is not on the GPU).
struct TileRef {
    float layer = 0.0f;
    float level = 0.0f;
    // How far the tile has faded in since its upload: frames / fadeFrames, 1 once done (and for
    // the resident levels).
    float fade = 1.0f;
};

// A streamed terrain's heights: the tiles in memory (HeightTileCache) and on the GPU (one
// GL_R32F array layer per tile, LRU under gpuBytes), and a coarse heightfield made of the
// resident levels for what needs the whole terrain at once (LOD boxes, water depth, shadow
// fitting). GL calls need the terrain's context current.
class StreamedHeights {
public:
    // Reads the resident levels (in memory and on the GPU) and makes the coarse field. Throws
    // Error naming the source or the budget (terrain.streaming.cpuBytes, gpuBytes, also when
    // the driver cannot hold the tile array gpuBytes asks for).
    StreamedHeights(GlContext& context, std::shared_ptr<const HeightTileSource> source,
                    const TerrainStreamingDesc& desc);

    const HeightTileSourceInfo& info() const { return m_source->info(); }
    // The resident levels resampled onto a grid over the field's exact extent.
    const Heightfield& coarse() const { return m_coarse; }
    // The ground at world (x, z) from the finest tile in memory there (core/TileHeightQuery).
    float heightAt(float x, float z) const;

    // Ends the frame before (its coarser-patch count) and starts one: tiles resolved from now on
    // count as in use.
    void beginFrame();
    // The tile a level-`level` patch with sample origin `origin` reads: its own when on the GPU
    // (uploaded now when it is in memory and this frame's uploads allow), else the nearest
    // ancestor that is, requesting the missing ones by `priority` (lower is sooner).
    TileRef resolve(int level, glm::ivec2 origin, float priority);
    // Counts a patch that drew coarser than its level, or one still fading in (for the stats).
    void countCoarser() { ++m_coarserPatches; }
    void countFading() { ++m_fadingPatches; }

    const gl::Texture& tiles() const { return m_tiles; }
    // R8, layer for layer with tiles(): 255 where a sample is a hole (its height filled).
    const gl::Texture& holes() const { return m_holes; }
    TerrainStreamingStats stats() const;
    // Blocks until every requested tile is read (tests, a converged view).
    void waitForReads() const { m_cache->waitIdle(); }

private:
    struct Slot {
        int layer = 0;
        std::uint64_t lastFrame = 0;
        std::uint64_t uploadedFrame = 0;
        bool pinned = false;
    };
    float fadeOf(const Slot& slot) const;

    HeightTileKey keyOf(int level, glm::ivec2 origin) const;
    // Uploads `tile` into a free or evicted layer; false when every layer is in use this frame.
    bool upload(const HeightTile& tile, bool pinned);

    std::shared_ptr<const HeightTileSource> m_source;
    TerrainStreamingDesc m_desc;
    std::unique_ptr<HeightTileCache> m_cache;
    Heightfield m_coarse;
    gl::Texture m_tiles;
    gl::Texture m_holes;
    std::unordered_map<HeightTileKey, Slot> m_slots;
    std::vector<int> m_freeLayers;
    std::vector<float> m_staging;
    std::vector<std::uint8_t> m_holeStaging;
    std::uint64_t m_frame = 0;
    int m_uploadsThisFrame = 0;
    std::uint64_t m_uploaded = 0;
    std::uint64_t m_gpuEvicted = 0;
    std::uint64_t m_coarserFrames = 0;
    std::size_t m_coarserPatches = 0; // in the frame in progress (or the last one drawn)
    std::size_t m_fadingPatches = 0;  // likewise
};

} // namespace terrain::detail
