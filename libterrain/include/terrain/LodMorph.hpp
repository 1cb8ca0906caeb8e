#pragma once

// The CDLOD vertex morph, on the CPU exactly as the terrain vertex shader must run it.
//
// A patch of level L draws one vertex every step = 2^L samples. Its "odd" vertices (grid
// coordinate an odd multiple of step) are not vertices of level L+1; as the morph factor k goes
// 0 -> 1 they slide to the even neighbour below them (toward smaller coordinates), so at k = 1 the
// patch has exactly the vertices of level L+1. k grows with the distance of the vertex's LOD point
// (its x, z at LodQuadtree::lodHeight) from the eye across the level's morph band
// [morphStart, morphEnd]. LodQuadtree chooses the ranges so that
// where a level-L patch meets a level-(L+1) patch, the fine patch's border vertices have k = 1 and
// the coarse patch's have k = 0: the two borders are the same polyline and there are no cracks.
//
// Shader mirror (GLSL 330), per vertex of the patch grid, aLocal in 0..quads:
//   uniform vec2 uOrigin; uniform float uStep; uniform vec2 uMorph;  // patch.origin/step/morph*
//   uniform vec2 uFieldMax;       // (width - 1, height - 1)
//   uniform float uScale;         // horizontalScale
//   uniform vec3 uEye;            // world eye
//   uniform sampler2D uHeights;   // R32F, heights() uploaded row 0 first, GL_LINEAR, clamp
//   uniform sampler2D uLodHeights; // R32F, LodQuadtree::lodGrid(), read with texelFetch
//   uniform float uLodSpacing;    // LodQuadtree::lodSpacing()
//   uniform vec2 uLodLast;        // (lodGridX() - 2, lodGridZ() - 2): the last cell
//   vec2 grid = uOrigin + aLocal * uStep;
//   vec2 g0 = clamp(grid, vec2(0.0), uFieldMax);
//   vec2 c = g0 / uLodSpacing; vec2 i = min(floor(c), uLodLast); vec2 f = c - i;
//   (h00, h10, h01, h11 = texelFetch of cells i, i + (1,0), i + (0,1), i + (1,1))
//   float h0 = mix(mix(h00, h10, f.x), mix(h01, h11, f.x), f.y);   // LodQuadtree::lodHeight
//   uniform float uLodVerticalWeight; // LodQuadtree::kLodVerticalWeight
//   vec3 o = vec3(g0.x * uScale, h0, g0.y * uScale) - uEye; o.y *= uLodVerticalWeight;
//   float d = length(o);
//   float k = uMorph.y > uMorph.x ? clamp((d - uMorph.x) / (uMorph.y - uMorph.x), 0.0, 1.0) : 0.0;
//   vec2 m = grid - fract(grid / (2.0 * uStep)) * (2.0 * uStep) * k;
//   vec2 mc = clamp(m, vec2(0.0), uFieldMax);
//   float h = texture(uHeights, (mc + 0.5) / (uFieldMax + 1.0)).r;
//   vec3 world = vec3(mc.x * uScale, h, mc.y * uScale);
//   vec2 uv = mc / uFieldMax;     // the colour texture's uv, as the full mesh's
// Morph before clamping: clamping first would put a border vertex off its level's grid and open a
// sliver where two levels meet at the field's edge.

#include <terrain/Heightfield.hpp>
#include <terrain/LodPatch.hpp>
#include <terrain/LodQuadtree.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace terrain {

// Morph factor in [0, 1] of a vertex at world distance d for a band [morphStart, morphEnd]; 0 when
// the band is empty (the top level).
inline float morphFactor(float distance, float morphStart, float morphEnd) {
    return morphEnd > morphStart
               ? glm::clamp((distance - morphStart) / (morphEnd - morphStart), 0.0f, 1.0f)
               : 0.0f;
}

// Grid position (sample column, row) of a level vertex after morphing by k: odd multiples of step
// move by k * step toward the even neighbour below; even ones stay.
inline glm::vec2 morphVertex(const glm::vec2& grid, float step, float k) {
    return grid - glm::fract(grid / (2.0f * step)) * (2.0f * step) * k;
}

// A patch vertex after morphing: world position and the uv of the colour texture.
struct MorphedVertex {
    // World position in world units.
    glm::vec3 position;
    // Texture coordinate over the whole field, 0..1.
    glm::vec2 uv;
    // Morph factor that was applied, 0..1.
    float morph;
};

// The full vertex function of the shader mirror above, for patch vertex (a, b) (0..quads) of a
// patch `tree` selected for `field`.
inline MorphedVertex morphedVertex(const Heightfield& field, const LodQuadtree& tree,
                                   const LodPatch& patch, const glm::ivec2& local,
                                   const glm::vec3& eye) {
    const glm::vec2 fieldMax(float(field.width() - 1), float(field.height() - 1));
    const glm::vec2 spacing = field.spacing();
    const glm::vec2 origin = field.origin();
    const float step = float(patch.step);
    const glm::vec2 grid = glm::vec2(patch.origin) + glm::vec2(local) * step;
    const glm::vec2 g0 = glm::clamp(grid, glm::vec2(0.0f), fieldMax);
    const float h0 = tree.lodHeight(g0);
    glm::vec3 offset =
        glm::vec3(origin.x + g0.x * spacing.x, h0, origin.y + g0.y * spacing.y) - eye;
    offset.y *= LodQuadtree::kLodVerticalWeight;
    const float d = glm::length(offset);
    const float k = morphFactor(d, patch.morphStart, patch.morphEnd);
    const glm::vec2 mc = glm::clamp(morphVertex(grid, step, k), glm::vec2(0.0f), fieldMax);
    const float h = field.heightAtSample(mc.x, mc.y);
    return {glm::vec3(origin.x + mc.x * spacing.x, h, origin.y + mc.y * spacing.y), mc / fieldMax,
            k};
}

} // namespace terrain
