#pragma once

#include <terrain/LodPatch.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <vector>

namespace terrain {

// Output of LodQuadtree::select, reused from frame to frame: clear() keeps the vectors' capacity,
// so a steady camera selects without allocating.
struct LodSelection {
    // Patches to draw, near to far in traversal order.
    std::vector<LodPatch> patches;
    // Nodes (or node quarters) rejected by the frustum, for debugging views and tests.
    std::vector<LodPatch> culled;
    // Per level L: (morphStart, morphEnd) in world units, the same values the patches carry.
    std::vector<glm::vec2> levelMorph;
    // Per level L: the selection range in world units (the last level's is unbounded: FLT_MAX).
    std::vector<float> levelRange;

    // Triangles of all patches: 2 * quads^2 each.
    std::size_t triangleCount() const {
        std::size_t n = 0;
        for (const LodPatch& p : patches) {
            n += std::size_t(p.quads) * std::size_t(p.quads) * 2;
        }
        return n;
    }
    void clear() {
        patches.clear();
        culled.clear();
        levelMorph.clear();
        levelRange.clear();
    }
};

} // namespace terrain
