// The CDLOD patch vertex: the exact shader mirror of terrain::morphedVertex (LodMorph.hpp).
layout(location = 0) in vec3 aLocal;       // patch grid vertex, 0..quads; z 1 for a skirt vertex
layout(location = 1) in vec4 aPatch;       // origin (column, row), step, level
layout(location = 2) in vec2 aMorph;       // morphStart, morphEnd (world units)
// A streamed terrain's tiles (StreamedHeights): the array layer and level of the tile the patch
// reads, and of the tile its vertices morph towards (its parent's level, or coarser).
layout(location = 3) in vec4 aTiles;
// Streamed: the height a skirt vertex hangs down to, and the least morph factor (above 0 while the
// patch's own tile fades in from its parent level's surface, TerrainStreamingDesc::fadeFrames).
layout(location = 4) in vec2 aStream;

#include "terrain_field.glsl"
uniform vec3 uLodEye;       // the eye the LOD distances are measured from
uniform sampler2D uLodHeights; // R32F LodQuadtree::lodGrid(), read with texelFetch
uniform float uLodSpacing;     // samples between LOD grid points
uniform vec2 uLodLast;         // index of the last LOD grid cell (points per side - 2)
uniform float uLodVerticalWeight; // LodQuadtree::kLodVerticalWeight
uniform bool uStreamed;            // heights from uTiles (per patch) instead of uHeights
uniform sampler2DArray uTiles;     // R32F tiles of (uTileSize + 3)^2 samples, GL_LINEAR
uniform sampler2DArray uTileHoles; // R8, layer for layer with uTiles: 1 where a sample is a hole
uniform float uTileSize;           // quads per tile side

// Grid position g (samples) in the samples of the level-`level` tile that holds the patch whose
// vertex (0, 0) is `origin`: its grid points are 2^level samples apart, with one sample of apron
// before the first, so its samples lie at the integers.
vec2 tileLocal(vec2 g, float level, vec2 origin) {
    float step = exp2(level);
    float span = uTileSize * step;
    vec2 tileOrigin = floor(origin / span) * span;
    return (g - tileOrigin) / step + 1.0;
}

// The height at grid position g from that tile, at array layer `layer`.
float tileHeight(vec2 g, float layer, float level, vec2 origin) {
    vec2 local = tileLocal(g, level, origin);
    return texture(uTiles, vec3((local + 0.5) / (uTileSize + 3.0), layer)).r;
}

// Whether that tile's sample nearest g is a hole (its height in uTiles is filled).
bool tileHole(vec2 g, float layer, float level, vec2 origin) {
    ivec2 local = ivec2(floor(tileLocal(g, level, origin) + 0.5));
    return texelFetch(uTileHoles, ivec3(local, int(layer)), 0).r > 0.5;
}

// Height and normal (central differences one grid point apart) from one tile.
vec4 tileSurface(vec2 g, float layer, float level, vec2 origin) {
    float d = exp2(level);
    float h = tileHeight(g, layer, level, origin);
    float left = tileHeight(g - vec2(d, 0.0), layer, level, origin);
    float right = tileHeight(g + vec2(d, 0.0), layer, level, origin);
    float down = tileHeight(g - vec2(0.0, d), layer, level, origin);
    float up = tileHeight(g + vec2(0.0, d), layer, level, origin);
    vec3 n = normalize(vec3((left - right) * uSpacing.y, 2.0 * d * uSpacing.x * uSpacing.y,
                            (down - up) * uSpacing.x));
    return vec4(n, h);
}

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
    float hole; // 1 at a streamed tile's hole sample, else 0 (in memory: terrain_holes.glsl's cells)
};

PatchVertex patchVertex() {
    vec2 origin = aPatch.xy;
    float step = aPatch.z;
    vec2 grid = origin + aLocal.xy * step;
    vec2 g0 = clamp(grid, vec2(0.0), uFieldMax);
    float h0 = lodHeight(g0);
    vec3 offset = vec3(uOrigin.x + g0.x * uSpacing.x, h0, uOrigin.y + g0.y * uSpacing.y) - uLodEye;
    offset.y *= uLodVerticalWeight;
    float d = length(offset);
    float k = aMorph.y > aMorph.x ? clamp((d - aMorph.x) / (aMorph.y - aMorph.x), 0.0, 1.0) : 0.0;
    k = max(k, aStream.y);
    vec2 m = grid - fract(grid / (2.0 * step)) * (2.0 * step) * k;
    vec2 mc = clamp(m, vec2(0.0), uFieldMax);
    PatchVertex v;
    if (uStreamed) {
        // Blending towards the parent tile's heights as the vertex morphs makes a fully morphed
        // vertex read exactly what the coarser neighbour patch reads there: no cracks, whatever
        // reduction made the levels (a file's averaged overviews are not every other sample).
        vec4 own = tileSurface(mc, aTiles.x, aTiles.y, origin);
        vec4 parent = tileSurface(mc, aTiles.z, aTiles.w, origin);
        vec4 s = mix(own, parent, k);
        // A skirt vertex hangs below its border vertex (same place, normal and hole), closing
        // the gap to a neighbour that reads a tile of another level while one is on its way;
        // not along the field's own edges, where it would show as a wall.
        bool skirt = aLocal.z > 0.5 && all(greaterThan(mc, vec2(0.0))) &&
                     all(lessThan(mc, uFieldMax));
        float y = skirt ? min(aStream.x, s.w) : s.w;
        v.world = vec3(uOrigin.x + mc.x * uSpacing.x, y, uOrigin.y + mc.y * uSpacing.y);
        v.normal = normalize(s.xyz);
        v.uv = mc / uFieldMax;
        v.morph = k;
        v.level = aPatch.w;
        // The vertex's own sample in the tile it reads: a triangle touching a hole is dropped.
        v.hole = tileHole(g0, aTiles.x, aTiles.y, origin) ? 1.0 : 0.0;
        return v;
    }
    float h = texture(uHeights, (mc + 0.5) / (uFieldMax + 1.0)).r;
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
    v.hole = 0.0;
    return v;
}
