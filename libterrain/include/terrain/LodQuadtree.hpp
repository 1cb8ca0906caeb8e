#pragma once

// Chunked LOD in the style of CDLOD (Strugar 2010), GL-free.
//
// The field is covered by a quadtree: a leaf (level 0) node spans patchSize x patchSize quads, a
// level-L node 2^L times that; the root (top level) spans the whole field. Every node keeps the
// min/max height of the samples under it, so its box is exact (a tree known only from a coarse
// copy keeps conservative boxes instead, see its constructor). select() walks the tree from the
// root and returns the patches to draw (LodSelection), each a fixed patchSize grid (or a quarter
// of one) with vertex spacing 2^L samples:
//   - level L is used inside range(L) of the eye; a node inside range(L-1) is split and each child
//     is either selected at level L-1 or, when outside range(L-1), drawn as a quarter at level L;
//   - nodes outside the view frustum are dropped (recorded in LodSelection::culled);
//   - the vertices of a level-L patch morph to level L+1 over [morphStart(L), morphEnd(L)] (see
//     LodMorph.hpp for the vertex function).
// Distances are measured to a vertex's "LOD point": its (x, z) with the height lodHeight(x, z),
// bilinear between local means of the field every lodSpacing() samples (a smoothed, coarse
// version of the terrain), not its own height. A node's distance box spans the LOD heights over it.
// Why: the rule below adds each level's box diagonal to the next range, and with the true heights a
// rough field's tiny fine-level nodes have diagonals of its local relief (0.4 world units for a
// 0.05-wide leaf of the 8193^2 island), which inflated every fine range several times over and
// made the triangle count grow with the field's resolution. LOD heights vary smoothly, and their
// vertical offsets from the eye weigh kLodVerticalWeight in the distance, so a node's box is
// about as tall as it is wide even on steep slopes. Frustum culling uses the true heights.
// No cracks: with D(L) the largest 3D box diagonal of a level-L node and f the morph fraction, the
// ranges satisfy range(L+1) >= range(L) + D(L) / (1 - f). Any patch drawn at level L lies in a
// level-L node that reaches into range(L), so its vertices are within range(L) + D(L) of the eye,
// which is before the level-(L+1) morph starts; and the level-(L+1) geometry it touches lies
// outside range(L), where the level-L morph is complete. Neighbouring levels differ by at most
// one and their shared borders coincide after the morph. range(0) is finestRange, or with a known
// screen the distance at which full-resolution vertices are vertexSpacingPixels apart on screen;
// each next range is max(2 * range(L), range(L) + D(L) / (1 - f)); the top level's is unbounded,
// so the whole field is always drawn. morphEnd(L) is 1% of the band short of range(L), a margin
// for float rounding. An orthographic screen (a shadow map) draws one uniform level, unmorphed.
//
// Triangle count depends on the view, not on the field size: each level contributes a roughly
// constant number of patches, so an 8k x 8k field costs a few more levels than a 257^2 one.

#include <terrain/Frustum.hpp>
#include <terrain/LodQuadtreeDesc.hpp>
#include <terrain/LodScreen.hpp>
#include <terrain/LodSelection.hpp>
#include <terrain/LodSettings.hpp>

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace terrain {

class Heightfield;

class LodQuadtree {
public:
    // Builds node bounds from the field (one pass over the samples). Throws Error for an invalid
    // desc or an empty field.
    explicit LodQuadtree(const Heightfield& field, const LodQuadtreeDesc& desc = {});
    // A tree over a width x height field with `spacing` that is known only through `coarse`, a
    // reduced copy over the same world extent (a streamed terrain's resident levels): node boxes
    // are the coarse heights over each node widened by their local relief (the detail the copy
    // leaves out), the LOD distance heights the copy's at the grid points.
    // Its memory follows the copy, not the field: boxes are stored from the first level whose
    // nodes span a cell of the copy (firstStoredLevel()); a finer node, about which the copy knows
    // no more, takes its ancestor's box there, and the LOD grid is no finer than those nodes. So a
    // 432000^2 raster over a 257^2 copy holds about as much as a 32769^2 one (memoryBytes()).
    LodQuadtree(int width, int height, glm::vec2 spacing, const Heightfield& coarse,
                const LodQuadtreeDesc& desc = {});

    // Quads per patch side.
    int patchSize() const { return m_patchSize; }
    // Number of levels, >= 1; level levels() - 1 is the single root.
    int levels() const { return int(m_levels.size()); }
    // Field size in samples, the world distance between samples along x and z, and the world
    // (x, z) of sample (0, 0) (Heightfield::spacing and origin).
    int width() const { return m_width; }
    int height() const { return m_height; }
    glm::vec2 spacing() const { return m_spacing; }
    glm::vec2 origin() const { return m_origin; }
    // Nodes along x and z at a level.
    int nodesX(int level) const { return m_levels[std::size_t(level)].nodesX; }
    int nodesZ(int level) const { return m_levels[std::size_t(level)].nodesZ; }
    // Samples per node side at a level: patchSize * 2^level.
    int nodeSize(int level) const { return m_patchSize << level; }
    // (min, max) world height of node (x, z) of a level. Below firstStoredLevel() it is the box
    // of the node's ancestor at that level.
    glm::vec2 nodeHeights(int level, int x, int z) const {
        const int up = std::max(m_firstStored - level, 0);
        const Level& l = m_levels[std::size_t(level + up)];
        return l.bounds[std::size_t(z >> up) * std::size_t(l.nodesX) + std::size_t(x >> up)];
    }
    // The finest level whose node boxes are stored: 0 for a tree built from the field itself.
    int firstStoredLevel() const { return m_firstStored; }
    // Bytes the tree holds: node boxes and the LOD grid.
    std::size_t memoryBytes() const;
    // Weight of vertical offsets in LOD distances: sqrt(dx^2 + (w dy)^2 + dz^2). Below 1 so that
    // a steep slope does not make a node's box much taller than wide; flying high still lowers
    // the detail below, at half the rate.
    static constexpr float kLodVerticalWeight = 0.5f;

    // Largest 3D diagonal of a node's distance box (LOD heights, vertical weighted) at a level;
    // below firstStoredLevel() a bound on it from the LOD grid's steepest cell (at least the
    // largest diagonal, which is what the no-crack rule needs).
    float maxDiagonal(int level) const { return m_levels[std::size_t(level)].maxDiagonal; }
    // (min, max) LOD height over node (x, z) of a level: what the distances are measured to
    // (computed from the LOD grid below firstStoredLevel()).
    glm::vec2 nodeLodHeights(int level, int x, int z) const {
        const Level& l = m_levels[std::size_t(level)];
        if (level < m_firstStored) {
            const int size = nodeSize(level);
            return lodRange(x * size, z * size, size);
        }
        return l.lodBounds[std::size_t(z) * std::size_t(l.nodesX) + std::size_t(x)];
    }

    // The distance reference: samples between the LOD height grid's points, its points per side
    // (x, z), its values (row-major; point (x, z) is the mean height of the samples within half
    // a spacing of sample (x * spacing, z * spacing)), and the bilinear height at grid position g
    // (column, row) -- the terrain vertex shader runs the same function.
    int lodSpacing() const { return m_lodSpacing; }
    int lodGridX() const { return m_lodGridX; }
    int lodGridZ() const { return m_lodGridZ; }
    const std::vector<float>& lodGrid() const { return m_lodGrid; }
    float lodHeight(const glm::vec2& g) const {
        const glm::vec2 c = g / float(m_lodSpacing);
        const glm::vec2 i =
            glm::min(glm::floor(c), glm::vec2(float(m_lodGridX - 2), float(m_lodGridZ - 2)));
        const glm::vec2 f = c - i;
        const std::size_t x = std::size_t(i.x);
        const std::size_t z = std::size_t(i.y);
        const std::size_t n = std::size_t(m_lodGridX);
        const float* row0 = m_lodGrid.data() + z * n;
        const float* row1 = row0 + n;
        const float h0 = row0[x] + (row0[x + 1] - row0[x]) * f.x;
        const float h1 = row1[x] + (row1[x + 1] - row1[x]) * f.x;
        return h0 + (h1 - h0) * f.y;
    }

    // Per-level ranges and morph bands for these settings and screen (what select() uses).
    // Throws Error for invalid settings.
    void ranges(const LodSettings& settings, std::vector<float>& range,
                std::vector<glm::vec2>& morph, const LodScreen& screen = {}) const;

    // Chooses the patches to draw for a camera: viewProjection = projection * view (GL clip
    // space), eye = the camera's world position, screen = how the view maps lengths to pixels
    // (LodScreen::fromProjection; unknown by default, which keeps world-distance ranges). Clears
    // and fills out, reusing its storage. Does not allocate once out has grown, never throws for
    // valid settings (settings.validate() is the only throw).
    void select(const glm::mat4& viewProjection, const glm::vec3& eye, const LodSettings& settings,
                LodSelection& out, const LodScreen& screen = {}) const;

    // The level an orthographic screen draws everywhere: the finest whose vertices are at least
    // settings.vertexSpacingPixels apart (the top level if none is).
    int uniformLevel(const LodSettings& settings, const LodScreen& screen) const;

private:
    struct Level {
        int nodesX = 0;
        int nodesZ = 0;
        float maxDiagonal = 0.0f;
        // (min, max) height and LOD height per node, row-major; empty below m_firstStored.
        std::vector<glm::vec2> bounds;
        std::vector<glm::vec2> lodBounds;
    };
    struct Context;

    bool selectNode(Context& ctx, int level, int x, int z, bool parentInside) const;
    void addPatch(Context& ctx, int level, int x0, int z0, int quads, glm::vec2 heights,
                  std::vector<LodPatch>& to) const;
    // Box of the samples [x0, x0 + size] x [z0, z0 + size] clipped to the field.
    void box(int x0, int z0, int size, glm::vec2 heights, glm::vec3& lo, glm::vec3& hi) const;

    int m_width = 0;
    int m_height = 0;
    glm::vec2 m_spacing{1.0f};
    glm::vec2 m_origin{0.0f};
    // World (x, z) of sample (column, row).
    glm::vec2 worldXZ(float column, float row) const {
        return m_origin + glm::vec2(column, row) * m_spacing;
    }
    int m_patchSize = LodQuadtreeDesc::kDefaultPatchSize;
    std::vector<Level> m_levels;
    int m_firstStored = 0;
    int m_lodSpacing = 1;
    int m_lodGridX = 2;
    int m_lodGridZ = 2;
    std::vector<float> m_lodGrid;

    // Boxes are stored from the first level whose nodes are at least storedNodeSamples wide
    // (m_firstStored; 0 stores every level).
    void initLevels(int width, int height, glm::vec2 spacing, glm::vec2 origin,
                    const LodQuadtreeDesc& desc, double storedNodeSamples = 0.0);
    // Parents' boxes from the first stored level's, then every stored node's LOD range and each
    // level's diagonal.
    void finishLevels();
    // Bound on maxDiagonal for the levels below m_firstStored, whose nodes each lie inside one
    // cell of the LOD grid.
    void boundUnstoredDiagonals();
    void buildLodGrid(const Heightfield& field);
    glm::vec2 lodRange(int x0, int z0, int size) const;
};

} // namespace terrain
