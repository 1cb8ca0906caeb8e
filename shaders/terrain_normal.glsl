// The terrain's normal at any world (x, z), from its heights at sample resolution: central
// differences one sample apart on the bilinear heights, as terrain_patch.glsl does per vertex,
// here per fragment so a coarse LOD triangle still shades with the finest level's detail.
#include "terrain_field.glsl"

vec3 fieldNormalAt(vec2 xz) {
    vec2 texel = 1.0 / (uFieldMax + 1.0);
    vec2 g = clamp((xz - uOrigin) / uSpacing, vec2(0.0), uFieldMax);
    vec2 at = (g + 0.5) * texel;
    float left = texture(uHeights, at - vec2(texel.x, 0.0)).r;
    float right = texture(uHeights, at + vec2(texel.x, 0.0)).r;
    float down = texture(uHeights, at - vec2(0.0, texel.y)).r;
    float up = texture(uHeights, at + vec2(0.0, texel.y)).r;
    return normalize(vec3((left - right) * uSpacing.y, 2.0 * uSpacing.x * uSpacing.y,
                          (down - up) * uSpacing.x));
}
