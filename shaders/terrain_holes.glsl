// Holes in the heightfield (nodata, NaN): in memory, a cell with a hole at any corner is not part
// of the surface, whatever the LOD of the triangle over it, so the fragment is dropped by its
// cell. A streamed terrain has no full-resolution cells: a triangle is dropped where it touches
// a hole sample of the tile it reads (PatchVertex.hole, interpolated: above 0 everywhere but
// along the side away from the hole), so holes are cut at each level's own resolution.
uniform bool uHasHoles;            // false: the field has no holes (no fetch)
uniform usampler2D uCellHoles;     // R8UI, (width - 1) x (height - 1): 1 where a cell is a hole
uniform bool uStreamed;            // the vertex stage's (terrain_patch.glsl)
#include "terrain_field.glsl"

bool inHole(vec3 world, float vertexHole) {
    if (uStreamed) {
        return vertexHole > 0.0;
    }
    if (!uHasHoles) {
        return false;
    }
    ivec2 size = textureSize(uCellHoles, 0);
    ivec2 cell = clamp(ivec2(floor((world.xz - uOrigin) / uSpacing)), ivec2(0), size - 1);
    return texelFetch(uCellHoles, cell, 0).r != 0u;
}
