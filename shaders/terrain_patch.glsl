// The CDLOD patch vertex: the exact shader mirror of terrain::morphedVertex (LodMorph.hpp).
layout(location = 0) in vec2 aLocal;       // patch grid vertex, 0..quads
layout(location = 1) in vec4 aPatch;       // origin (column, row), step, level
layout(location = 2) in vec2 aMorph;       // morphStart, morphEnd (world units)

uniform sampler2D uHeights; // R32F world heights, row 0 first, GL_LINEAR, clamp to edge
uniform vec2 uFieldMax;     // (width - 1, height - 1)
uniform float uScale;       // horizontalScale
uniform vec3 uLodEye;       // the eye the LOD distances are measured from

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
    float h0 = texelFetch(uHeights, ivec2(g0), 0).r;
    float d = distance(uLodEye, vec3(g0.x * uScale, h0, g0.y * uScale));
    float k = aMorph.y > aMorph.x ? clamp((d - aMorph.x) / (aMorph.y - aMorph.x), 0.0, 1.0) : 0.0;
    vec2 m = grid - fract(grid / (2.0 * step)) * (2.0 * step) * k;
    vec2 mc = clamp(m, vec2(0.0), uFieldMax);
    float h = texture(uHeights, (mc + 0.5) / (uFieldMax + 1.0)).r;
    PatchVertex v;
    v.world = vec3(mc.x * uScale, h, mc.y * uScale);
    // Central differences of the heights, one sample apart, as TerrainMesh and
    // Heightfield::normal use; per vertex, not per fragment, because fragments are what llvmpipe
    // pays for.
    vec2 texel = 1.0 / (uFieldMax + 1.0);
    vec2 at = (mc + 0.5) * texel;
    float left = texture(uHeights, at - vec2(texel.x, 0.0)).r;
    float right = texture(uHeights, at + vec2(texel.x, 0.0)).r;
    float down = texture(uHeights, at - vec2(0.0, texel.y)).r;
    float up = texture(uHeights, at + vec2(0.0, texel.y)).r;
    v.normal = normalize(vec3(left - right, 2.0 * uScale, down - up));
    v.uv = mc / uFieldMax;
    v.morph = k;
    v.level = aPatch.w;
    return v;
}
