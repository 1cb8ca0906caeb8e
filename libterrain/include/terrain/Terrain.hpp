#pragma once

#include <terrain/FrameInputs.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/LodSelection.hpp>
#include <terrain/TerrainDesc.hpp>
#include <terrain/TerrainStreamingStats.hpp>

#include <cstdint>
#include <memory>

namespace terrain {

class HeightTileSource;

// The heightfield terrain, drawn with chunked level of detail (CDLOD, see LodQuadtree.hpp): the
// heights live in a float texture and every patch is one instance of a fixed grid whose vertices
// morph between levels in the vertex shader, so the cost follows the screen, not the data.
class Terrain {
public:
    // Loads or generates the heightfield and uploads it. Throws Error naming the file or field.
    Terrain(GlContext& context, const TerrainDesc& desc);
    // From a heightfield already in memory.
    Terrain(GlContext& context, Heightfield field, const TerrainDesc& desc);
    // Streamed from `source` a tile at a time (docs/streaming.md) under desc.streaming's budgets,
    // whether or not desc.streaming.enabled is set; the first constructor streams desc.heightmap
    // (or the island) this way when it is. heightfield() is then a coarse copy made of the
    // resident levels. Throws Error naming the source or the budget.
    Terrain(GlContext& context, std::shared_ptr<const HeightTileSource> source,
            const TerrainDesc& desc);
    // The heightfield the first constructor would load or generate for `desc`, without GL: safe
    // on any thread, so a caller can load it while its GL thread does other work (Scene does).
    // For a streamed desc, the coarse copy of its resident levels that heightfield() of the
    // streamed terrain will be (to fit a scene to). Throws Error naming the file or field.
    static Heightfield loadHeightfield(const TerrainDesc& desc);
    ~Terrain();
    Terrain(const Terrain&) = delete;
    Terrain& operator=(const Terrain&) = delete;
    Terrain(Terrain&&) noexcept;
    Terrain& operator=(Terrain&&) noexcept;

    // Starts a frame of a streamed terrain (nothing otherwise): the tiles the draws that follow
    // use count as in use, and the frame's GPU uploads (desc.streaming.uploadsPerFrame) start
    // over. Scene calls it once a frame; without it, each draw() starts a frame of its own.
    void beginFrame();
    // Selects the patches for frame.view and draws them into the bound framebuffer. Never throws.
    // A streamed terrain draws the tiles it has, each missing one's nearest ancestor in its
    // place, and asks for the missing ones: none of that waits for a read.
    void draw(const FrameInputs& frame);
    // Shadow casting, in two steps so a caller can skip unchanged frames: choose the patches for
    // `view` (the light's orthographic view, its viewport the shadow map's size) and return a
    // signature of that choice; then draw that choice depth-only. The casters are one uniform
    // level whose vertices are kShadowCasterTexels apart across the map or more (a step across
    // the ground, whatever the sun's slant): finer geometry would hardly change the map (at 8
    // texels the island's peaks cast visibly less shadow), and it does not depend on the camera,
    // so a moving camera keeps a cached shadow map valid.
    std::uint64_t selectForDepth(const RenderView& view);
    void drawDepth(const RenderView& view);
    static constexpr float kShadowCasterTexels = 4.0f;
    // A number that changes whenever the heightfield or its upload changes, unique among the
    // process's terrains.
    std::uint64_t contentVersion() const;

    void setDebugView(TerrainDebugView view);
    TerrainDebugView debugView() const;

    // The heightfield, or a streamed terrain's coarse copy of its resident levels (what water
    // depth, LOD bounds and shadow fitting then use).
    const Heightfield& heightfield() const;
    // The ground height at world (x, z), clamped to the field's border: heightfield().heightAt,
    // or for a streamed terrain the finest tile in memory there (its coarse copy over a hole in
    // it). For camera collision and anything else that meets the ground the terrain draws.
    float heightAt(float x, float z) const;
    // Whether the heights are streamed, what the streaming did, and a wait until every tile
    // asked for so far is in memory (the next frames upload them): tests and converged views.
    bool streamed() const;
    TerrainStreamingStats streamingStats() const;
    void waitForStreamedTiles() const;
    // GL name of the heights' R32F texture (row 0 first, GL_TEXTURE_2D), for effects that need
    // the ground, such as water depth, and for interop with an application's own GL code.
    std::uint32_t heightTextureName() const;
    const TerrainDesc& desc() const;
    // The selection of the last draw (patches, culled nodes, triangle count).
    const LodSelection& lastSelection() const;
    // A number that changes whenever the set of drawn patches changes (for shadow caching).
    std::uint64_t selectionSignature() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
