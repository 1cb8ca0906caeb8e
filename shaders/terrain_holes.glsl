// Holes in the heightfield (nodata, NaN): a cell with a hole at any corner is not part of the
// surface, whatever the LOD of the triangle over it, so the fragment is dropped by its cell.
uniform bool uHasHoles;            // false: the field has no holes (no fetch)
uniform usampler2D uCellHoles;     // R8UI, (width - 1) x (height - 1): 1 where a cell is a hole
#include "terrain_field.glsl"

bool inHole(vec3 world) {
    if (!uHasHoles) {
        return false;
    }
    ivec2 size = textureSize(uCellHoles, 0);
    ivec2 cell = clamp(ivec2(floor((world.xz - uOrigin) / uSpacing)), ivec2(0), size - 1);
    return texelFetch(uCellHoles, cell, 0).r != 0u;
}
