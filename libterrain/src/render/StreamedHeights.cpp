#include "render/StreamedHeights.hpp"

#include <terrain/Error.hpp>

#include "core/CoarseHeightfield.hpp"
#include "core/TileHeightQuery.hpp"
#include "render/TextureUnits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace terrain::detail {

namespace {

// Bytes of one GPU tile: (tileSize + 3)^2 floats and as many bytes of its hole mask.
std::size_t layerBytes(int tileSize) {
    const auto s = std::size_t(tileSize + 3);
    return s * s * (sizeof(float) + 1);
}

} // namespace

StreamedHeights::StreamedHeights(GlContext& context, std::shared_ptr<const HeightTileSource> source,
                                 const TerrainStreamingDesc& desc)
    : m_source(std::move(source))
    , m_desc(desc) {
    m_cache = std::make_unique<HeightTileCache>(
        m_source, HeightTileCacheDesc{.cpuBytes = desc.cpuBytes,
                                      .threads = desc.threads,
                                      .residentLevels = desc.residentLevels});
    const HeightTileSourceInfo& i = info();
    GLint maxLayers = 0;
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
    const std::size_t bytes = layerBytes(i.tileSize);
    const int layers = int(std::min<std::size_t>(desc.gpuBytes / bytes, std::size_t(maxLayers)));
    const std::size_t pinned = m_cache->stats().residentTiles;
    if (std::size_t(layers) < pinned + 1) {
        throw Error(ErrorCode::LimitExceeded,
                    "terrain.streaming.gpuBytes: " + std::to_string(desc.gpuBytes) +
                        " bytes hold " + std::to_string(layers) + " tiles of " +
                        std::to_string(bytes) + " bytes, fewer than the " +
                        std::to_string(pinned + 1) + " the coarsest " +
                        std::to_string(desc.residentLevels) +
                        " levels and one more need; raise it or lower "
                        "terrain.streaming.residentLevels");
    }
    const int samples = i.tileSize + 3;
    m_tiles = gl::Texture::createStorage2DArray(samples, samples, layers, GL_R32F, GL_RED, GL_FLOAT,
                                                {.mipmaps = false,
                                                 .wrap = GL_CLAMP_TO_EDGE,
                                                 .minFilter = GL_LINEAR,
                                                 .magFilter = GL_LINEAR});
    // Where a tile's samples are holes: the heights are filled there (the GPU filters between
    // samples, and a NaN would spread into every triangle that touches it), and the mask lets
    // the fragments over them be dropped.
    m_holes =
        gl::Texture::createStorage2DArray(samples, samples, layers, GL_R8, GL_RED, GL_UNSIGNED_BYTE,
                                          {.mipmaps = false,
                                           .wrap = GL_CLAMP_TO_EDGE,
                                           .minFilter = GL_NEAREST,
                                           .magFilter = GL_NEAREST});
    context.checkAllocation("the streamed height tiles (" + std::to_string(layers) + " layers of " +
                                std::to_string(samples) + "^2 R32F and R8)",
                            std::uint64_t(layers) * bytes,
                            "lower terrain.streaming.gpuBytes to what the GPU holds");
    m_tiles.setLabel("terrain height tiles");
    m_holes.setLabel("terrain height tile holes");
    for (int layer = layers - 1; layer >= 0; --layer) {
        m_freeLayers.push_back(layer);
    }
    const int lowest = std::max(0, i.levels - desc.residentLevels);
    for (int level = i.levels - 1; level >= lowest; --level) {
        for (int z = 0; z < i.tilesZ(level); ++z) {
            for (int x = 0; x < i.tilesX(level); ++x) {
                upload(*m_cache->find({level, x, z}), true);
            }
        }
    }
    m_coarse = coarseHeightfield(*m_cache, desc.residentLevels);
}

void StreamedHeights::beginFrame() {
    // The frame before is done: count it if it drew coarser somewhere.
    m_coarserFrames += m_coarserPatches > 0 ? 1 : 0;
    ++m_frame;
    m_uploadsThisFrame = 0;
    m_coarserPatches = 0;
    m_fadingPatches = 0;
    m_cache->beginFrame();
}

HeightTileKey StreamedHeights::keyOf(int level, glm::ivec2 origin) const {
    const int span = info().tileSize << level;
    const int x = std::clamp(origin.x / span, 0, info().tilesX(level) - 1);
    const int z = std::clamp(origin.y / span, 0, info().tilesZ(level) - 1);
    return {level, x, z};
}

TileRef StreamedHeights::resolve(int level, glm::ivec2 origin, float priority) {
    const int levels = info().levels;
    for (int l = std::min(level, levels - 1); l < levels; ++l) {
        const HeightTileKey key = keyOf(l, origin);
        const auto slot = m_slots.find(key);
        if (slot != m_slots.end()) {
            slot->second.lastFrame = m_frame;
            return {float(slot->second.layer), float(l), fadeOf(slot->second)};
        }
        // Asked for whether or not it can be uploaded now: it keeps its place in the queue.
        const std::shared_ptr<const HeightTile> tile = m_cache->request(key, priority);
        if (tile && m_uploadsThisFrame < m_desc.uploadsPerFrame && upload(*tile, false)) {
            ++m_uploadsThisFrame;
            const Slot& uploaded = m_slots.at(key);
            return {float(uploaded.layer), float(l), fadeOf(uploaded)};
        }
    }
    // Unreachable: the top level is pinned on the GPU.
    return {0.0f, float(levels - 1)};
}

bool StreamedHeights::upload(const HeightTile& tile, bool pinned) {
    int layer = -1;
    if (!m_freeLayers.empty()) {
        layer = m_freeLayers.back();
        m_freeLayers.pop_back();
    } else {
        // The least recently used tile not used this frame (a few hundred layers: a scan is
        // cheaper than keeping an order for a handful of evictions a frame).
        auto oldest = m_slots.end();
        for (auto it = m_slots.begin(); it != m_slots.end(); ++it) {
            if (!it->second.pinned && it->second.lastFrame < m_frame &&
                (oldest == m_slots.end() || it->second.lastFrame < oldest->second.lastFrame)) {
                oldest = it;
            }
        }
        if (oldest == m_slots.end()) {
            return false;
        }
        layer = oldest->second.layer;
        m_slots.erase(oldest);
        ++m_gpuEvicted;
    }
    // Holes take the tile's lowest height, and are marked in the mask.
    m_staging.assign(tile.heights.begin(), tile.heights.end());
    m_holeStaging.assign(m_staging.size(), 0);
    for (std::size_t k = 0; k < m_staging.size(); ++k) {
        if (std::isnan(m_staging[k])) {
            m_staging[k] = tile.minHeight;
            m_holeStaging[k] = 255;
        }
    }
    m_tiles.bind(units::kHeightTiles);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, layer, tile.samples, tile.samples, 1, GL_RED,
                    GL_FLOAT, m_staging.data());
    m_holes.bind(units::kHeightTileHoles);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, layer, tile.samples, tile.samples, 1, GL_RED,
                    GL_UNSIGNED_BYTE, m_holeStaging.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    m_slots[tile.key] = Slot{layer, m_frame, m_frame, pinned};
    ++m_uploaded;
    return true;
}

float StreamedHeights::fadeOf(const Slot& slot) const {
    if (slot.pinned || m_desc.fadeFrames == 0) {
        return 1.0f;
    }
    return std::min(1.0f, float(m_frame - slot.uploadedFrame) / float(m_desc.fadeFrames));
}

TerrainStreamingStats StreamedHeights::stats() const {
    TerrainStreamingStats s;
    s.enabled = true;
    s.width = info().width;
    s.height = info().height;
    s.levels = info().levels;
    s.cpu = m_cache->stats();
    s.gpuTiles = m_slots.size();
    s.gpuBytes = m_slots.size() * layerBytes(info().tileSize);
    s.uploaded = m_uploaded;
    s.gpuEvicted = m_gpuEvicted;
    s.frames = m_frame;
    // The frame in progress counts once it has a coarser patch: it will when it ends.
    s.coarserFrames = m_coarserFrames + (m_coarserPatches > 0 ? 1 : 0);
    s.coarserPatches = m_coarserPatches;
    s.fadingPatches = m_fadingPatches;
    return s;
}

float StreamedHeights::heightAt(float x, float z) const {
    return heightFromTiles(*m_cache, m_coarse, x, z);
}

} // namespace terrain::detail
