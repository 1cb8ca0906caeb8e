#pragma once

#include <glm/vec2.hpp>

namespace terrain {

// One patch to draw, as chosen by LodQuadtree::select: a grid of quads x quads quads whose vertex
// (a, b), a along x and b along z, 0 <= a, b <= quads, is at sample (column, row)
//   grid = origin + (a, b) * step
// before morphing and clamping (see LodMorph.hpp for the exact vertex function the shader runs).
// The patch may extend past the field's last sample; those vertices clamp to the border.
struct LodPatch {
    // Sample (column j, row i) of the patch's vertex (0, 0); a multiple of quads * step.
    glm::ivec2 origin{0, 0};
    // LOD level, 0 = full resolution.
    int level = 0;
    // Samples between neighbouring patch vertices: 2^level.
    int step = 1;
    // Quads per side: the tree's patchSize for a whole node, patchSize / 2 for a node quarter.
    int quads = 0;
    // World (x, z) of the patch's vertex (0, 0): the field's origin + origin * spacing.
    glm::vec2 worldOrigin{0.0f, 0.0f};
    // World extent along x and z: quads * step * spacing (before clamping at the border).
    glm::vec2 worldSize{0.0f, 0.0f};
    // World distance from the eye at which vertices start morphing (morph factor 0).
    float morphStart = 0.0f;
    // World distance at which the morph completes (factor 1); equal to morphStart at the top
    // level, which never morphs.
    float morphEnd = 0.0f;
    // Lowest and highest world height under the patch (its box's y extent).
    float minHeight = 0.0f;
    float maxHeight = 0.0f;
};

} // namespace terrain
