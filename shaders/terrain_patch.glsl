// The CDLOD patch vertex: the exact shader mirror of terrain::morphedVertex (LodMorph.hpp).
layout(location = 0) in vec2 aLocal;       // patch grid vertex, 0..quads
layout(location = 1) in vec4 aPatch;       // origin (column, row), step, level
layout(location = 2) in vec2 aMorph;       // morphStart, morphEnd (world units)

#include "terrain_field.glsl"
uniform vec3 uLodEye;       // the eye the LOD distances are measured from
uniform sampler2D uLodHeights; // R32F LodQuadtree::lodGrid(), read with texelFetch
uniform float uLodSpacing;     // samples between LOD grid points
uniform vec2 uLodLast;         // index of the last LOD grid cell (points per side - 2)
uniform float uLodVerticalWeight; // LodQuadtree::kLodVerticalWeight

// LodQuadtree::lodHeight: the coarse height the LOD distances are measured to.
float lodHeight(vec2 g) {
    vec2 c = g / uLodSpacing;
    vec2 i = min(floor(c), uLodLast);
    vec2 f = c - i;
    ivec2 k = ivec2(i);
    float h00 = texelFetch(uLodHeights, k, 0).r;
    float h10 = texelFetch(uLodHeights, k + ivec2(1, 0), 0).r;
    float h01 = texelFetch(uLodHeights, k + ivec2(0, 1), 0).r;
    float h11 = texelFetch(uLodHeights, k + ivec2(1, 1), 0).r;
    float h0 = h00 + (h10 - h00) * f.x;
    float h1 = h01 + (h11 - h01) * f.x;
    return h0 + (h1 - h0) * f.y;
}

struct PatchVertex {
    vec3 world;
    vec3 normal; // full-resolution normal (central differences) at the vertex
    vec2 uv;
    float morph;
    float level;
};

PatchVertex patchVertex() {
    vec2 origin = aPatch.xy;
    float step = aPatch.z;
    vec2 grid = origin + aLocal * step;
    vec2 g0 = clamp(grid, vec2(0.0), uFieldMax);
    float h0 = lodHeight(g0);
    vec3 offset = vec3(uOrigin.x + g0.x * uSpacing.x, h0, uOrigin.y + g0.y * uSpacing.y) - uLodEye;
    offset.y *= uLodVerticalWeight;
    float d = length(offset);
    float k = aMorph.y > aMorph.x ? clamp((d - aMorph.x) / (aMorph.y - aMorph.x), 0.0, 1.0) : 0.0;
    vec2 m = grid - fract(grid / (2.0 * step)) * (2.0 * step) * k;
    vec2 mc = clamp(m, vec2(0.0), uFieldMax);
    float h = texture(uHeights, (mc + 0.5) / (uFieldMax + 1.0)).r;
    PatchVertex v;
    v.world = vec3(uOrigin.x + mc.x * uSpacing.x, h, uOrigin.y + mc.y * uSpacing.y);
    // Central differences of the heights, one sample apart, as TerrainMesh and
    // Heightfield::normal use; per vertex, not per fragment, because fragments are what llvmpipe
    // pays for.
    vec2 texel = 1.0 / (uFieldMax + 1.0);
    vec2 at = (mc + 0.5) * texel;
    float left = texture(uHeights, at - vec2(texel.x, 0.0)).r;
    float right = texture(uHeights, at + vec2(texel.x, 0.0)).r;
    float down = texture(uHeights, at - vec2(0.0, texel.y)).r;
    float up = texture(uHeights, at + vec2(0.0, texel.y)).r;
    v.normal = normalize(vec3((left - right) * uSpacing.y, 2.0 * uSpacing.x * uSpacing.y,
                              (down - up) * uSpacing.x));
    v.uv = mc / uFieldMax;
    v.morph = k;
    v.level = aPatch.w;
    return v;
}
