#pragma once

// Chunked LOD in the style of CDLOD (Strugar 2010), GL-free.
//
// The field is covered by a quadtree: a leaf (level 0) node spans patchSize x patchSize quads, a
// level-L node 2^L times that; the root (top level) spans the whole field. Every node keeps the
// min/max height of the samples under it, so its box is exact. select() walks the tree from the
// root and returns the patches to draw (LodSelection), each a fixed patchSize grid (or a quarter
// of one) with vertex spacing 2^L samples:
//   - level L is used inside range(L) of the eye; a node inside range(L-1) is split and each child
//     is either selected at level L-1 or, when outside range(L-1), drawn as a quarter at level L;
//   - nodes outside the view frustum are dropped (recorded in LodSelection::culled);
//   - the vertices of a level-L patch morph to level L+1 over [morphStart(L), morphEnd(L)] (see
//     LodMorph.hpp for the vertex function).
// No cracks: with D(L) the largest 3D box diagonal of a level-L node and f the morph fraction, the
// ranges satisfy range(L+1) >= range(L) + D(L) / (1 - f). Any patch drawn at level L lies in a
// level-L node that reaches into range(L), so its vertices are within range(L) + D(L) of the eye,
// which is before the level-(L+1) morph starts; and the level-(L+1) geometry it touches lies
// outside range(L), where the level-L morph is complete. Neighbouring levels differ by at most
// one and their shared borders coincide after the morph. range(0) is finestRange; each next range
// is max(2 * range(L), range(L) + D(L) / (1 - f)); the top level's is unbounded, so the whole field
// is always drawn. morphEnd(L) is 1% of the band short of range(L), a margin for float rounding.
//
// Triangle count depends on the view, not on the field size: each level contributes a roughly
// constant number of patches, so an 8k x 8k field costs a few more levels than a 257^2 one.

#include <terrain/Frustum.hpp>
#include <terrain/LodQuadtreeDesc.hpp>
#include <terrain/LodSelection.hpp>
#include <terrain/LodSettings.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace terrain {

class Heightfield;

class LodQuadtree {
public:
    // Builds node bounds from the field (one pass over the samples). Throws Error for an invalid
    // desc or an empty field.
    explicit LodQuadtree(const Heightfield& field, const LodQuadtreeDesc& desc = {});

    // Quads per patch side.
    int patchSize() const { return m_patchSize; }
    // Number of levels, >= 1; level levels() - 1 is the single root.
    int levels() const { return int(m_levels.size()); }
    // Field size in samples and its horizontal scale.
    int width() const { return m_width; }
    int height() const { return m_height; }
    float horizontalScale() const { return m_scale; }
    // Nodes along x and z at a level.
    int nodesX(int level) const { return m_levels[std::size_t(level)].nodesX; }
    int nodesZ(int level) const { return m_levels[std::size_t(level)].nodesZ; }
    // Samples per node side at a level: patchSize * 2^level.
    int nodeSize(int level) const { return m_patchSize << level; }
    // (min, max) world height of node (x, z) of a level.
    glm::vec2 nodeHeights(int level, int x, int z) const {
        const Level& l = m_levels[std::size_t(level)];
        return l.bounds[std::size_t(z) * std::size_t(l.nodesX) + std::size_t(x)];
    }
    // Largest 3D diagonal of a node's box at a level, world units.
    float maxDiagonal(int level) const { return m_levels[std::size_t(level)].maxDiagonal; }

    // Per-level ranges and morph bands for these settings (what select() uses). Throws Error for
    // invalid settings.
    void ranges(const LodSettings& settings, std::vector<float>& range,
                std::vector<glm::vec2>& morph) const;

    // Chooses the patches to draw for a camera: viewProjection = projection * view (GL clip
    // space), eye = the camera's world position. Clears and fills out, reusing its storage. Does
    // not allocate once out has grown, never throws for valid settings (settings.validate() is
    // the only throw).
    void select(const glm::mat4& viewProjection, const glm::vec3& eye, const LodSettings& settings,
                LodSelection& out) const;

private:
    struct Level {
        int nodesX = 0;
        int nodesZ = 0;
        float maxDiagonal = 0.0f;
        std::vector<glm::vec2> bounds; // (min, max) height per node, row-major
    };
    struct Context;

    bool selectNode(Context& ctx, int level, int x, int z, bool parentInside) const;
    void addPatch(Context& ctx, int level, int x0, int z0, int quads, glm::vec2 heights,
                  std::vector<LodPatch>& to) const;
    // Box of the samples [x0, x0 + size] x [z0, z0 + size] clipped to the field.
    void box(int x0, int z0, int size, glm::vec2 heights, glm::vec3& lo, glm::vec3& hi) const;

    int m_width = 0;
    int m_height = 0;
    float m_scale = 1.0f;
    int m_patchSize = LodQuadtreeDesc::kDefaultPatchSize;
    std::vector<Level> m_levels;
};

} // namespace terrain
