#include <terrain/Error.hpp>
#include <terrain/Image.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/LodQuadtree.hpp>
#include <terrain/Skybox.hpp>
#include <terrain/Terrain.hpp>

#include "core/CoarseHeightfield.hpp"
#include "core/GridMesh.hpp"
#include "core/HeightDifferences.hpp"
#include "core/ProceduralTextures.hpp"
#include "core/SplatMap.hpp"
#include "core/TerrainLayerMaps.hpp"
#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/FrameBlock.hpp"
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"
#include "render/StreamedHeights.hpp"
#include "render/TextureUnits.hpp"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <future>
#include <limits>
#include <optional>
#include <vector>

namespace terrain {

namespace {

// Per-instance data of one patch, as terrain_patch.glsl reads it.
struct PatchInstance {
    float originX, originZ, step, level;
    float morphStart, morphEnd;
    // Streamed: the layer and level of the tile the patch reads, and of the one it morphs to.
    float tileLayer, tileLevel, parentLayer, parentLevel;
    // Streamed: the world height its skirt hangs down to, and the least morph factor of its
    // vertices (above 0 while its own tile fades in from its parent level's surface).
    float skirtBottom, leastMorph;
};

// The per-patch attributes of the bound vertex array, from the instance buffer bound to
// GL_ARRAY_BUFFER (each grid has one of its own, read from its start).
void instanceAttributes(const gl::VertexArray& vao) {
    vao.floatAttribute(1, 4, sizeof(PatchInstance), 0, 1);
    vao.floatAttribute(2, 2, sizeof(PatchInstance), offsetof(PatchInstance, morphStart), 1);
    vao.floatAttribute(3, 4, sizeof(PatchInstance), offsetof(PatchInstance, tileLayer), 1);
    vao.floatAttribute(4, 2, sizeof(PatchInstance), offsetof(PatchInstance, skirtBottom), 1);
}

// A patch grid of `quads` x `quads` quads: vertex positions 0..quads and triangle indices, then
// a skirt round it (drawn by a streamed terrain only, whose neighbouring patches can read tiles
// of different levels while one is on its way).
//
// Each grid has its patch instances in a buffer of its own, which its vertex array reads from
// offset 0: with the quarter grid's instances after the full grid's in one buffer, the quarter
// array's attribute offsets moved with the count of full patches (the reflection's view and the
// main one differ), and llvmpipe, which keys its vertex code on those offsets, compiled the
// vertex program again (60-90 ms in the third frame, cold).
struct PatchGrid {
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::Buffer instances;
    gl::VertexArray vao;
    GLsizei indexCount = 0;      // the surface
    GLsizei skirtIndexCount = 0; // the skirt, after the surface's
    int quads = 0;
};

PatchGrid makeGrid(int quads, const char* label) {
    PatchGrid grid;
    grid.quads = quads;
    // The patch's local sample offsets 0..quads and 1 for a skirt vertex, 0 for the surface's;
    // the shader places and scales them.
    const std::vector<float> points = detail::gridPoints(quads, 0.0f, float(quads));
    const std::vector<int> border = detail::gridBorder(quads);
    std::vector<float> local;
    local.reserve((points.size() / 2 + border.size()) * 3);
    for (std::size_t k = 0; k < points.size(); k += 2) {
        local.insert(local.end(), {points[k], points[k + 1], 0.0f});
    }
    for (const int b : border) {
        local.insert(local.end(),
                     {points[std::size_t(b) * 2], points[std::size_t(b) * 2 + 1], 1.0f});
    }
    std::vector<std::uint16_t> index = detail::gridTriangles<std::uint16_t>(quads);
    const std::vector<std::uint16_t> skirt =
        detail::skirtTriangles<std::uint16_t>(quads, std::uint16_t(points.size() / 2));
    grid.indexCount = GLsizei(index.size());
    grid.skirtIndexCount = GLsizei(skirt.size());
    index.insert(index.end(), skirt.begin(), skirt.end());
    grid.vao = gl::VertexArray::create();
    grid.vao.bind();
    grid.vertices = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(local));
    grid.vao.floatAttribute(0, 3, 3 * sizeof(float), 0);
    grid.indices =
        gl::Buffer::create(GL_ELEMENT_ARRAY_BUFFER, std::span<const std::uint16_t>(index));
    grid.instances = gl::Buffer::create();
    grid.instances.setLabel(label);
    glBindBuffer(GL_ARRAY_BUFFER, grid.instances.id());
    instanceAttributes(grid.vao);
    glBindVertexArray(0);
    return grid;
}

std::uint64_t nextContentVersion() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

// FNV-1a over what each patch draws: equal signatures mean the same geometry.
std::uint64_t signatureOf(const LodSelection& selection) {
    std::uint64_t hash = 1469598103934665603ULL;
    auto mix = [&](std::uint64_t v) { hash = (hash ^ v) * 1099511628211ULL; };
    for (const LodPatch& p : selection.patches) {
        mix(std::uint64_t(std::uint32_t(p.origin.x)) << 32 | std::uint32_t(p.origin.y));
        mix(std::uint64_t(std::uint32_t(p.level)) << 32 | std::uint32_t(p.quads));
    }
    return hash;
}

// A texture without mipmaps, clamped at the edges, straight from `data` (row 0 first, rows
// `alignment`-byte aligned).
gl::Texture clampedTexture(int width, int height, GLenum internalFormat, GLenum format, GLenum type,
                           GLenum filter, const void* data, int alignment = 4) {
    gl::Texture texture = gl::Texture::createStorage2D(
        width, height, internalFormat, format, type,
        {.mipmaps = false, .wrap = GL_CLAMP_TO_EDGE, .minFilter = filter, .magFilter = filter});
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, type, data);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    return texture;
}

// A one-channel float texture of width * height floats.
gl::Texture floatTexture(int width, int height, const float* data, GLenum filter) {
    return clampedTexture(width, height, GL_R32F, GL_RED, GL_FLOAT, filter, data);
}

// detail::HeightDifferences as an RG16_SNORM texture, filtered as the heights are.
gl::Texture differenceTexture(int width, int height, const std::int16_t* texels) {
    return clampedTexture(width, height, GL_RG16_SNORM, GL_RG, GL_SHORT, GL_LINEAR, texels);
}

// One byte per cell (the quad between four samples), 1 where any corner is a hole: a fragment
// finds its cell with one fetch, at every LOD.
gl::Texture cellHoleTexture(const Heightfield& field) {
    const int w = field.width() - 1;
    const int h = field.height() - 1;
    std::vector<std::uint8_t> cells(std::size_t(w) * std::size_t(h));
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            cells[std::size_t(i) * std::size_t(w) + std::size_t(j)] =
                field.cellIsHole(i, j) ? 1 : 0;
        }
    }
    return clampedTexture(w, h, GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, GL_NEAREST, cells.data(),
                          1);
}

// Sets `promise` to what `make` returns, or to the exception it throws.
template <class T, class Make>
void fulfil(std::promise<T>& promise, Make make) {
    try {
        promise.set_value(make());
    } catch (...) {
        promise.set_exception(std::current_exception());
    }
}

// How `view` shows world lengths, for the levels' screen-space spacing. An orthographic view (the
// shadow casters' light) by its steps across the ground: a low sun foreshortens the ground along
// the map's y, and a level chosen by that axis's scale drew the casters two or three times as
// fine as asked under the default sun, 19.5 degrees up.
LodScreen screenOf(const RenderView& view) {
    const LodScreen screen = LodScreen::fromProjection(view.projection, view.viewport.height);
    return screen.orthographic
               ? LodScreen::fromOrthographicView(view.viewProjection(), view.viewport)
               : screen;
}

std::shared_ptr<const HeightTileSource> streamedSourceFor(const TerrainDesc& desc) {
    desc.validate();
    const int tile = desc.streaming.tileSize;
    return desc.heightmap.empty() ? HeightTileSource::island(desc.island, tile)
                                  : HeightTileSource::open(desc.heightmap, desc.heightfield, tile);
}

} // namespace

Heightfield Terrain::loadHeightfield(const TerrainDesc& desc) {
    desc.validate();
    if (desc.streaming.enabled) {
        // The resident levels only: a few tiles, read again (and kept) by the terrain.
        const HeightTileCache cache(streamedSourceFor(desc),
                                    {.cpuBytes = desc.streaming.cpuBytes,
                                     .threads = 1,
                                     .residentLevels = desc.streaming.residentLevels});
        return detail::coarseHeightfield(cache, desc.streaming.residentLevels);
    }
    return desc.heightmap.empty() ? generateIsland(desc.island)
                                  : Heightfield::load(desc.heightmap, desc.heightfield);
}

struct Terrain::Impl {
    // A streamed patch's tiles; whether it draws an ancestor's tile (its own is not on the GPU)
    // or is still fading in (its own has just arrived); whether it hangs a skirt: it does either,
    // or touches a patch that does, so their shared edge may lie at two levels' heights.
    struct PatchTiles {
        detail::TileRef own;
        detail::TileRef parent;
        bool coarser = false;
        bool fading = false;
        bool skirt = false;
    };
    TerrainDesc desc;
    // The heightfield, or for a streamed terrain the coarse copy of its resident levels.
    Heightfield field;
    std::optional<detail::StreamedHeights> streamed;
    std::optional<LodQuadtree> tree;
    gl::Texture heights;
    // The fragment normals' one-tap differences (detail::HeightDifferences); only when the
    // fragments take their normals from the field (TerrainDesc::fragmentNormals, in memory).
    gl::Texture differences;
    float differenceScale = 1.0f;
    gl::Texture lodHeights; // the LOD distance reference, LodQuadtree::lodGrid()
    gl::Texture cellHoles;  // R8UI per cell, 1 where a corner is a hole; only with holes
    gl::Texture colour;
    gl::Texture detail;
    gl::Texture splat;     // TerrainDesc::splatMap's weights, RGBA8
    gl::Texture layerMaps; // TerrainDesc::layerMaps: a 2D array, one RGBA8 layer per material layer
    detail::ProgramVariants<detail::TerrainProgram> programs;
    detail::ProgramVariants<detail::TerrainDepthProgram> depthPrograms;
    detail::FrameBlock frameBlock;
    PatchGrid full;
    PatchGrid quarter;
    LodSelection selection;
    LodSelection depthSelection;
    std::vector<PatchTiles> tiles;      // the selection's, when streamed
    std::vector<PatchTiles> depthTiles; // the depth selection's, when streamed
    std::vector<PatchInstance> upload;
    TerrainDebugView debugView = TerrainDebugView::None;
    glm::vec3 depthEye{0.0f};
    // Unique per terrain in the process: a new Terrain at the address of an old one must not
    // find a shadow map cached for the old one still valid.
    std::uint64_t contentVersion = nextContentVersion();
    std::uint64_t signature = 0;
    bool explicitFrames = false; // beginFrame() was called: draws do not start frames

    // Uploads the selection's patches, full ones first; returns how many are full-size. Without
    // `morph` every patch keeps its own level's grid (k = 0), so the geometry depends on the
    // selection alone and not on where the eye is inside a morph band: shadow maps stay valid.
    // `chosenTiles` are the patches' tiles from resolveTiles (empty when not streamed).
    std::size_t uploadPatches(const LodSelection& chosen,
                              const std::vector<PatchTiles>& chosenTiles, bool morph = true) {
        upload.clear();
        for (int pass = 0; pass < 2; ++pass) {
            for (std::size_t k = 0; k < chosen.patches.size(); ++k) {
                const LodPatch& p = chosen.patches[k];
                if ((p.quads == full.quads) == (pass == 0)) {
                    const PatchTiles t = streamed ? chosenTiles[k] : PatchTiles{};
                    // Down to the box's floor, which holds the heights either level draws along
                    // the patch's edges, and as far again. Without a skirt its walls have no
                    // height (no fragments): a hole in the terrain would show them hanging
                    // below it.
                    const float skirtBottom = t.skirt ? p.minHeight - (p.maxHeight - p.minHeight)
                                                      : std::numeric_limits<float>::max();
                    const float leastMorph = morph && t.fading ? 1.0f - t.own.fade : 0.0f;
                    upload.push_back({float(p.origin.x), float(p.origin.y), float(p.step),
                                      float(p.level), morph ? p.morphStart : 0.0f,
                                      morph ? p.morphEnd : 0.0f, t.own.layer, t.own.level,
                                      t.parent.layer, t.parent.level, skirtBottom, leastMorph});
                }
            }
        }
        std::size_t fullCount = 0;
        for (const LodPatch& p : chosen.patches) {
            fullCount += p.quads == full.quads ? 1 : 0;
        }
        const std::span<const PatchInstance> all(upload);
        full.instances.upload(GL_ARRAY_BUFFER, std::as_bytes(all.first(fullCount)), GL_STREAM_DRAW);
        quarter.instances.upload(GL_ARRAY_BUFFER, std::as_bytes(all.subspan(fullCount)),
                                 GL_STREAM_DRAW);
        return fullCount;
    }

    // A streamed selection's tiles, once per selection (uploading what can be): for each patch
    // its own level's (or the nearest ancestor on the GPU) and its parent level's, which its
    // vertices morph towards (the top level's own for the top). Nothing when not streamed.
    void resolveTiles(const LodSelection& chosen, std::vector<PatchTiles>& out) {
        out.clear();
        if (!streamed) {
            return;
        }
        const int levels = streamed->info().levels;
        for (const LodPatch& p : chosen.patches) {
            const float priority = p.morphStart;
            const detail::TileRef own = streamed->resolve(p.level, p.origin, priority);
            const detail::TileRef parent =
                p.level + 1 < levels ? streamed->resolve(p.level + 1, p.origin, priority) : own;
            const bool coarser = own.level > float(std::min(p.level, levels - 1));
            const bool fading = !coarser && own.fade < 1.0f;
            if (coarser) {
                streamed->countCoarser();
            }
            if (fading) {
                streamed->countFading();
            }
            out.push_back({own, parent, coarser, fading, coarser || fading});
        }
        // Their neighbours too (a few such patches at a time, while tiles arrive).
        for (std::size_t c = 0; c < out.size(); ++c) {
            if (!out[c].coarser && !out[c].fading) {
                continue;
            }
            const LodPatch& coarse = chosen.patches[c];
            for (std::size_t k = 0; k < out.size(); ++k) {
                out[k].skirt = out[k].skirt || touches(chosen.patches[k], coarse);
            }
        }
    }

    // Whether two patches share a border point (in samples).
    static bool touches(const LodPatch& a, const LodPatch& b) {
        const int sa = a.quads * a.step;
        const int sb = b.quads * b.step;
        return a.origin.x <= b.origin.x + sb && b.origin.x <= a.origin.x + sa &&
               a.origin.y <= b.origin.y + sb && b.origin.y <= a.origin.y + sa;
    }

    void bindField(const detail::TerrainFieldUniforms& uniforms, const glm::vec3& lodEye) const {
        uniforms.set(*tree, lodEye, bool(cellHoles), streamed ? streamed->info().tileSize : 0);
        if (streamed) {
            streamed->tiles().bind(detail::units::kHeightTiles);
            streamed->holes().bind(detail::units::kHeightTileHoles);
        }
        heights.bind(detail::units::kHeights);
        lodHeights.bind(detail::units::kLodHeights);
        if (cellHoles) {
            cellHoles.bind(detail::units::kCellHoles);
        }
    }

    // A streamed terrain has no full-resolution texture for the fragments: its vertices' normals.
    bool usesFragmentNormals() const { return desc.fragmentNormals && !streamed; }

    // A streamed terrain draws the skirts too: in memory neighbouring patches meet exactly.
    GLsizei indexCount(const PatchGrid& grid) const {
        return grid.indexCount + (streamed ? grid.skirtIndexCount : 0);
    }

    void drawPatches(std::size_t fullCount) const {
        const std::size_t quarterCount = upload.size() - fullCount;
        if (fullCount > 0) {
            full.vao.bind();
            glDrawElementsInstanced(GL_TRIANGLES, indexCount(full), GL_UNSIGNED_SHORT, nullptr,
                                    GLsizei(fullCount));
        }
        if (quarterCount > 0) {
            quarter.vao.bind();
            glDrawElementsInstanced(GL_TRIANGLES, indexCount(quarter), GL_UNSIGNED_SHORT, nullptr,
                                    GLsizei(quarterCount));
        }
        glBindVertexArray(0);
    }

    void build(GlContext& context) {
        context.makeCurrent();
        GLint maxSize = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
        if (field.width() > maxSize || field.height() > maxSize) {
            throw Error(ErrorCode::LimitExceeded,
                        "terrain: heightfield " + std::to_string(field.width()) + "x" +
                            std::to_string(field.height()) +
                            " exceeds the GL texture size limit of " + std::to_string(maxSize));
        }
        // The build's CPU work, on one worker thread in the order this one needs its results
        // while it uploads the heights and then the differences: the fragment normals' height
        // differences, the LOD tree, the layer maps. Made one after another rather than at once,
        // so the first is ready when the heights' upload ends (two cores: the uploads here, the
        // rest there). The promises outlive the worker, which is joined first.
        const bool wantDifferences = usesFragmentNormals() && desc.fragmentNormalTexture;
        const bool wantLayerMaps =
            desc.layerMaps && desc.layeredMaterial && desc.colourTexture.empty();
        std::promise<detail::HeightDifferences> differencesMade;
        std::promise<LodQuadtree> treeMade;
        std::promise<std::vector<Image>> layerMapsMade;
        std::future<detail::HeightDifferences> differencesReady = differencesMade.get_future();
        std::future<LodQuadtree> treeReady = treeMade.get_future();
        std::future<std::vector<Image>> layerMapsReady = layerMapsMade.get_future();
        const std::future<void> worker = std::async(std::launch::async, [&] {
            if (wantDifferences) {
                fulfil(differencesMade, [&] { return detail::heightDifferences(field); });
            }
            fulfil(treeMade, [&] {
                if (streamed) {
                    const HeightTileSourceInfo& info = streamed->info();
                    return LodQuadtree(info.width, info.height, info.spacing, field, desc.lodTree);
                }
                return LodQuadtree(field, desc.lodTree);
            });
            if (wantLayerMaps) {
                // 256^2 texels a tile: finer than the eye resolves at the tile sizes that suit
                // the layers, and 1 MiB with its mipmaps for all four.
                fulfil(layerMapsMade, [&] {
                    return desc.layerMapFolder.empty()
                               ? detail::proceduralTerrainLayerMaps(256)
                               : detail::loadTerrainLayerMaps(desc.layerMapFolder);
                });
            }
        });
        // Straight from the field's samples: a copy into an Image first would cost a second
        // 268 MB at 8193^2.
        heights = floatTexture(field.width(), field.height(), field.heights().data(), GL_LINEAR);
        context.checkAllocation("the terrain's " + std::to_string(field.width()) + "x" +
                                    std::to_string(field.height()) + " R32F height texture",
                                std::uint64_t(field.width()) * std::uint64_t(field.height()) * 4,
                                "stream it instead (terrain.streaming.enabled)");
        heights.setLabel("terrain heights");
        if (wantDifferences) {
            const detail::HeightDifferences d = differencesReady.get();
            differences = differenceTexture(field.width(), field.height(), d.texels.get());
            differenceScale = d.scale;
            context.checkAllocation(
                "the terrain's " + std::to_string(field.width()) + "x" +
                    std::to_string(field.height()) + " RG16 height-difference texture",
                std::uint64_t(field.width()) * std::uint64_t(field.height()) * 4,
                "read the normals from the heights (terrain.fragmentNormalTexture = false)");
            differences.setLabel("terrain height differences");
        }
        tree.emplace(treeReady.get());
        lodHeights =
            floatTexture(tree->lodGridX(), tree->lodGridZ(), tree->lodGrid().data(), GL_NEAREST);
        lodHeights.setLabel("terrain LOD heights");
        // A streamed terrain cuts its holes from its tiles' masks (its coarse copy's cells are
        // not the patches').
        if (field.holeCount() > 0 && !streamed) {
            cellHoles = cellHoleTexture(field);
            cellHoles.setLabel("terrain cell holes");
        }
        if (!desc.colourTexture.empty()) {
            // Raw, not sRGB: the shader combines it with the detail texture on the encoded values,
            // as the reference did, and decodes once.
            colour = gl::Texture::create2D(Image::load(desc.colourTexture),
                                           {.srgb = false, .wrap = GL_CLAMP_TO_EDGE});
            // Tiled detailLevel times, so mostly minified: filtered within the nearest mipmap
            // level, as the layer maps are (below), which took 2-5% off a single-threaded frame
            // of the reference data; in a detail map's noise the step between levels does not
            // show (frames PSNR 53 dB).
            detail = gl::Texture::create2D(desc.detailTexture.empty()
                                               ? detail::detailNoiseTexture(256, 3)
                                               : Image::load(desc.detailTexture),
                                           {.minFilter = GL_LINEAR_MIPMAP_NEAREST});
        }
        if (!desc.splatMap.empty() && desc.layeredMaterial && desc.colourTexture.empty()) {
            splat = gl::Texture::create2D(detail::loadSplatWeights(desc.splatMap),
                                          {.srgb = false, .wrap = GL_CLAMP_TO_EDGE});
            splat.setLabel("terrain splat map");
        }
        if (wantLayerMaps) {
            // Filtered within the nearest mipmap level: blending two levels made each of the
            // fragment's three taps cost a software rasteriser about twice as much (5% of a
            // frame), and in these busy detail maps the step between levels does not show
            // (docs/picture.md).
            layerMaps = gl::Texture::create2DArray(layerMapsReady.get(),
                                                   {.minFilter = GL_LINEAR_MIPMAP_NEAREST});
            layerMaps.setLabel("terrain layer maps");
        }
        full = makeGrid(tree->patchSize(), "terrain patch instances");
        quarter = makeGrid(tree->patchSize() / 2, "terrain quarter patch instances");
    }

    static std::unique_ptr<Impl> inMemory(GlContext& context, Heightfield field,
                                          const TerrainDesc& desc) {
        desc.validate();
        if (field.empty()) {
            throw Error(ErrorCode::InvalidValue, "terrain: the heightfield is empty");
        }
        auto impl = std::make_unique<Impl>();
        impl->desc = desc;
        impl->field = std::move(field);
        impl->build(context);
        return impl;
    }

    static std::unique_ptr<Impl> streamedFrom(GlContext& context,
                                              std::shared_ptr<const HeightTileSource> source,
                                              const TerrainDesc& desc) {
        desc.validate();
        if (!source) {
            throw Error(ErrorCode::InvalidValue, "terrain: no height tile source");
        }
        auto impl = std::make_unique<Impl>();
        impl->desc = desc;
        context.makeCurrent();
        impl->streamed.emplace(context, std::move(source), desc.streaming);
        // The coarse copy stands in for the field wherever the whole terrain is needed at once.
        impl->field = impl->streamed->coarse();
        impl->build(context);
        return impl;
    }
};

Terrain::Terrain(GlContext& context, const TerrainDesc& desc)
    : m_impl(desc.streaming.enabled ? Impl::streamedFrom(context, streamedSourceFor(desc), desc)
                                    : Impl::inMemory(context, loadHeightfield(desc), desc)) {}

Terrain::Terrain(GlContext& context, std::shared_ptr<const HeightTileSource> source,
                 const TerrainDesc& desc)
    : m_impl(Impl::streamedFrom(context, std::move(source), desc)) {}

Terrain::Terrain(GlContext& context, Heightfield field, const TerrainDesc& desc)
    : m_impl(Impl::inMemory(context, std::move(field), desc)) {}

Terrain::~Terrain() = default;
Terrain::Terrain(Terrain&&) noexcept = default;
Terrain& Terrain::operator=(Terrain&&) noexcept = default;

void Terrain::beginFrame() {
    Impl& s = *m_impl;
    if (s.streamed) {
        s.streamed->beginFrame();
        s.explicitFrames = true;
    }
}

void Terrain::draw(const FrameInputs& frame) {
    Impl& s = *m_impl;
    const TerrainDesc& d = s.desc;
    if (s.streamed && !s.explicitFrames) {
        s.streamed->beginFrame();
    }
    s.tree->select(frame.view.viewProjection(), frame.view.eye, d.lod, s.selection,
                   screenOf(frame.view));
    s.signature = signatureOf(s.selection);
    s.resolveTiles(s.selection, s.tiles);
    const std::size_t fullCount = s.uploadPatches(s.selection, s.tiles);
    const bool fragmentNormals = s.usesFragmentNormals();
    const bool debugLevels = s.debugView == TerrainDebugView::LodLevels;
    const detail::TerrainProgram& p =
        s.programs.get({{"uStreamed", bool(s.streamed)},
                        {"uHasHoles", bool(s.cellHoles)},
                        {"uTextured", bool(s.colour)},
                        {"uLayered", d.layeredMaterial},
                        {"uFragmentNormals", fragmentNormals},
                        {"uDifferenceTexture", bool(s.differences)},
                        {"uSplat", bool(s.splat)},
                        {"uLayerMaps", bool(s.layerMaps)},
                        {"uDebugLevels", debugLevels},
                        {"uSpecularHighlight", d.specular > 0.0f},
                        {"uShadowEnabled", frame.shadow != nullptr},
                        {"uShadowPcf", detail::ShadowUniforms::usesPcfKernel(frame.shadow)}});
    p.program.use();
    s.frameBlock.use(frame);
    p.shadow.set(frame.shadow);
    s.bindField(p.field, frame.view.eye);
    p.textured.set(bool(s.colour));
    p.colour.set(detail::units::kColour);
    p.detail.set(detail::units::kDetail);
    if (s.colour) {
        s.colour.bind(detail::units::kColour);
        s.detail.bind(detail::units::kDetail);
    }
    p.detailLevel.set(d.detailLevel);
    p.coastHeight.set(d.coastHeight);
    p.snowHeight.set(d.snowHeight);
    p.material.set(d.ambient, d.diffuse, d.specular, d.shininess);
    p.specularHighlight.set(d.specular > 0.0f);
    p.debugLevels.set(debugLevels);
    p.layered.set(d.layeredMaterial);
    p.fragmentNormals.set(fragmentNormals);
    p.differenceTexture.set(bool(s.differences));
    p.heightDifferences.set(detail::units::kHeightDifferences);
    p.differenceScale.set(s.differenceScale);
    if (s.differences) {
        s.differences.bind(detail::units::kHeightDifferences);
    }
    p.splat.set(bool(s.splat));
    p.splatMap.set(detail::units::kSplat);
    if (s.splat) {
        s.splat.bind(detail::units::kSplat);
    }
    p.layerMaps.set(bool(s.layerMaps));
    p.layerMap.set(detail::units::kLayerMaps);
    p.layerMapScale.set(d.layerMapScale);
    if (s.layerMaps) {
        s.layerMaps.bind(detail::units::kLayerMaps);
    }
    p.sky.set(detail::units::kSky);
    if (frame.sky != nullptr) {
        gl::bindTexture(GL_TEXTURE_CUBE_MAP, frame.sky->cubeMapName(), detail::units::kSky);
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    if (s.debugView == TerrainDebugView::Wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    }
    // The clip distance the program writes is on in every view (one without a clip plane gets
    // (0, 0, 0, 1), which clips nothing): a driver that keys its vertex code on the clip distances
    // enabled (llvmpipe) then compiles one for the reflection and the main view, not two
    // (0.06 s of the first frame there).
    const bool clipping = glIsEnabled(GL_CLIP_DISTANCE0) == GL_TRUE;
    glEnable(GL_CLIP_DISTANCE0);
    s.drawPatches(fullCount);
    if (!clipping) {
        glDisable(GL_CLIP_DISTANCE0);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
}

std::uint64_t Terrain::selectForDepth(const RenderView& view) {
    Impl& s = *m_impl;
    LodSettings casters = s.desc.lod;
    casters.finestRange = 0.0f; // the map's texels decide, not a world distance
    casters.vertexSpacingPixels = kShadowCasterTexels;
    s.tree->select(view.viewProjection(), view.eye, casters, s.depthSelection, screenOf(view));
    s.depthEye = view.eye;
    std::uint64_t signature = signatureOf(s.depthSelection);
    // The casters change as their tiles arrive: which tile each patch reads is part of what the
    // map shows.
    s.resolveTiles(s.depthSelection, s.depthTiles);
    // So do their skirts (hung while a neighbour draws an ancestor or fades in).
    for (const Impl::PatchTiles& t : s.depthTiles) {
        const std::uint64_t drawn =
            std::uint64_t(t.own.level * 64.0f + t.parent.level) * 2 + (t.skirt ? 1 : 0);
        signature = (signature ^ drawn) * 1099511628211ULL;
    }
    return signature;
}

void Terrain::drawDepth(const RenderView& view) {
    Impl& s = *m_impl;
    const std::size_t fullCount = s.uploadPatches(s.depthSelection, s.depthTiles, false);
    const detail::TerrainDepthProgram& p =
        s.depthPrograms.get({{"uStreamed", bool(s.streamed)}, {"uHasHoles", bool(s.cellHoles)}});
    p.program.use();
    p.viewProjection.set(view.viewProjection());
    s.bindField(p.field, s.depthEye);
    glDisable(GL_CULL_FACE);
    s.drawPatches(fullCount);
}

std::uint64_t Terrain::contentVersion() const {
    return m_impl->contentVersion;
}

void Terrain::setDebugView(TerrainDebugView view) {
    m_impl->debugView = view;
}
TerrainDebugView Terrain::debugView() const {
    return m_impl->debugView;
}
const Heightfield& Terrain::heightfield() const {
    return m_impl->field;
}
float Terrain::heightAt(float x, float z) const {
    return m_impl->streamed ? m_impl->streamed->heightAt(x, z) : m_impl->field.heightAt(x, z);
}

bool Terrain::streamed() const {
    return m_impl->streamed.has_value();
}
TerrainStreamingStats Terrain::streamingStats() const {
    return m_impl->streamed ? m_impl->streamed->stats() : TerrainStreamingStats{};
}
void Terrain::waitForStreamedTiles() const {
    if (m_impl->streamed) {
        m_impl->streamed->waitForReads();
    }
}
std::uint32_t Terrain::heightTextureName() const {
    return m_impl->heights.id();
}
const TerrainDesc& Terrain::desc() const {
    return m_impl->desc;
}
const LodSelection& Terrain::lastSelection() const {
    return m_impl->selection;
}
std::uint64_t Terrain::selectionSignature() const {
    return m_impl->signature;
}

} // namespace terrain
