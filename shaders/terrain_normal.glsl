// The terrain's normal at any world (x, z), from its heights at sample resolution: central
// differences one sample apart on the bilinear heights, as terrain_patch.glsl does per vertex,
// here per fragment so a coarse LOD triangle still shades with the finest level's detail.
// Those differences are the bilinear interpolation of each sample's own (the weights do not
// change under a shift of one sample, nor does the clamp at the edges), so with
// uDifferenceTexture they come from one tap of a texture of them (core/HeightDifferences), not
// four of the heights.
#include "terrain_field.glsl"
uniform bool uDifferenceTexture;      // TerrainDesc::fragmentNormalTexture
uniform sampler2D uHeightDifferences; // RG16_SNORM (left - right, down - up) / uDifferenceScale
uniform float uDifferenceScale;

vec3 fieldNormalAt(vec2 xz) {
    vec2 texel = 1.0 / (uFieldMax + 1.0);
    vec2 g = clamp((xz - uOrigin) / uSpacing, vec2(0.0), uFieldMax);
    vec2 at = (g + 0.5) * texel;
    vec2 d;
    if (uDifferenceTexture) {
        d = texture(uHeightDifferences, at).rg * uDifferenceScale;
    } else {
        vec2 dx = vec2(texel.x, 0.0);
        vec2 dz = vec2(0.0, texel.y);
        d.x = texture(uHeights, at - dx).r - texture(uHeights, at + dx).r;
        d.y = texture(uHeights, at - dz).r - texture(uHeights, at + dz).r;
    }
    return normalize(vec3(d.x * uSpacing.y, 2.0 * uSpacing.x * uSpacing.y, d.y * uSpacing.x));
}
