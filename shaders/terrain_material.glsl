// The layered terrain material: sand, grass, rock and snow, each with its own colour variation,
// blended by height, slope and world-space noise. Transitions are height-based (each layer's
// noise is its "height"; where two layers meet the higher one wins over a narrow band), so
// grass gives way to rock in patches along cracks rather than in a smooth fade. The noise is 3D
// in world space: cliffs are not stretched, with no triplanar projection needed, and no texture
// is read.

#include "value_noise.glsl"

// Albedo in sRGB-encoded values (decoded by the caller). `coast` and `snow` are the band heights
// (TerrainDesc, fitted to the terrain's range); `cell` a world length of a few samples, the
// noise's coarse scale.
// Value noise follows its lattice; a turned, sheared domain keeps the lattice's axes from
// showing as blocks where a threshold cuts the noise.
const mat3 kMaterialTurn = mat3(0.80, 0.36, -0.48, -0.60, 0.48, -0.64, 0.00, 0.80, 0.60);

uniform bool uSplat;         // TerrainDesc::splatMap given
uniform sampler2D uSplatMap; // rgba: weights of sand, grass, rock, snow

// `fieldUv`: the terrain's own texture coordinates (0..1 across the field), for the splat map.
vec3 layeredMaterial(vec3 world, vec3 normal, vec2 fieldUv, float coast, float snow, float cell) {
    vec3 p = kMaterialTurn * world;
    float coarse = valueNoise(p / (cell * 4.0));
    float fine = valueNoise(kMaterialTurn * p / cell + 17.0);
    float noise = coarse * 0.65 + fine * 0.35;
    float relief = max(snow - coast, 1e-3);
    float slope = 1.0 - normal.y; // 0 flat, 1 vertical

    // Each layer's presence before the height-based transition: a splat map's, or the rules'.
    vec4 w;
    if (uSplat) {
        w = texture(uSplatMap, fieldUv);
        w /= max(w.x + w.y + w.z + w.w, 1e-4);
    } else {
        float sandW = 1.0 - smoothstep(coast - 0.02 * relief, coast + 0.05 * relief,
                                       world.y + (noise - 0.5) * 0.08 * relief);
        float snowW = smoothstep(snow - 0.06 * relief, snow + 0.04 * relief,
                                 world.y + (noise - 0.5) * 0.2 * relief) *
                      (1.0 - smoothstep(0.3, 0.5, slope));
        float rockW = smoothstep(0.34, 0.56, slope + (coarse - 0.5) * 0.2);
        float grassW = max(1.0 - sandW - snowW - rockW, 0.0);
        w = vec4(sandW, grassW, rockW, snowW);
    }
    // Height-based blending: weight plus the layer's own noise height, then only what lies
    // within a narrow band of the highest survives.
    vec4 h = w + vec4(fine, coarse, 1.0 - fine, coarse) * 0.35;
    float top = max(max(h.x, h.y), max(h.z, h.w));
    vec4 k = max(h - (top - 0.2), 0.0) * step(0.001, w);
    k /= max(k.x + k.y + k.z + k.w, 1e-4);

    vec3 sand = vec3(0.78, 0.71, 0.52) * (0.88 + 0.24 * fine);
    vec3 grass = mix(vec3(0.20, 0.38, 0.10), vec3(0.40, 0.45, 0.18), coarse) * (0.8 + 0.4 * fine);
    // Rock in strata: its tone changes with height as sedimentary bands do.
    float strata = 0.5 + 0.5 * sin(world.y / (cell * 1.7) + coarse * 4.0);
    vec3 rock = mix(vec3(0.36, 0.33, 0.30), vec3(0.52, 0.48, 0.43), strata) * (0.75 + 0.4 * fine);
    vec3 snowColour = vec3(0.90, 0.93, 0.97) * (0.94 + 0.06 * fine);
    return sand * k.x + grass * k.y + rock * k.z + snowColour * k.w;
}
