#pragma once

namespace terrain {

// Per-frame knobs of LodQuadtree::select. Distances are world units from the eye to the nearest
// point of a node's box (3D, heights included), so flying high lowers the detail below.
struct LodSettings {
    // Range of level 0, the full-resolution level, in world units. 0 (the default) derives it from
    // the screen when select() is given a LodScreen (see vertexSpacingPixels), else uses 4
    // leaf-node widths (4 * patchSize * horizontalScale). Each coarser level's range is twice the
    // previous one, raised further where needed to keep the no-crack guarantee (see LodQuadtree).
    float finestRange = 0.0f;
    // Screen-space detail, used when finestRange is 0 and the view's LodScreen is known: a level
    // is used out to the distance where its vertices are this many pixels apart on screen, so the
    // triangles drawn depend on the target's resolution, not on the field's (default 6 pixels:
    // about the world-distance default at 800x600 with a 45 degree field of view). An orthographic
    // view draws the whole field at the finest level whose vertices are at least this far apart.
    float vertexSpacingPixels = 6.0f;
    // Share of each level's distance band [range(L-1), range(L)] over which vertices morph to the
    // next coarser level, in (0, 1) (default 0.3).
    float morphFraction = 0.3f;
    // Cull nodes whose box is outside the view-projection's frustum (default true).
    bool frustumCull = true;

    // Leaf-node widths of the default finestRange.
    static constexpr float kDefaultFinestRangeInLeaves = 4.0f;

    // Throws Error naming the field for a negative or non-finite range, a vertexSpacingPixels that
    // is not a positive number, or a morphFraction outside (0, 1).
    void validate() const;
};

} // namespace terrain
