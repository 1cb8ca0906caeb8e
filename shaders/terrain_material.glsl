// The layered terrain material: sand, grass, rock and snow, each with its own colour variation,
// blended by height, slope and world-space noise. Transitions are height-based (each layer's
// noise is its "height"; where two layers meet the higher one wins over a narrow band), so
// grass gives way to rock in patches along cracks rather than in a smooth fade. The noise is 3D
// in world space: cliffs are not stretched by it. With layer maps on, each layer's detail map
// (normal, shade, height; core/ProceduralTextures) is read for the two strongest layers at the
// point, in uniform control flow: taps inside per-fragment branches cost software rasterisers
// about ten times as much (docs/picture.md).

#include "value_noise.glsl"

// Albedo in sRGB-encoded values (decoded by the caller). `coast` and `snow` are the band heights
// (TerrainDesc, fitted to the terrain's range); `cell` a world length of a few samples, the
// noise's coarse scale.
// Value noise follows its lattice; a turned, sheared domain keeps the lattice's axes from
// showing as blocks where a threshold cuts the noise.
const mat3 kMaterialTurn = mat3(0.80, 0.36, -0.48, -0.60, 0.48, -0.64, 0.00, 0.80, 0.60);

uniform bool uSplat;         // TerrainDesc::splatMap given
uniform sampler2D uSplatMap; // rgba: weights of sand, grass, rock, snow
uniform bool uLayerMaps;          // TerrainDesc::layerMaps
uniform sampler2DArray uLayerMap; // one layer per material layer: normal xy, shade, height
uniform float uLayerMapScale;     // world size of one tile

// The index (0..3) and value of the largest of four weights, without branches.
vec2 strongest(vec4 k) {
    vec2 a = k.y > k.x ? vec2(1.0, k.y) : vec2(0.0, k.x);
    vec2 b = k.w > k.z ? vec2(3.0, k.w) : vec2(2.0, k.z);
    return b.y > a.y ? b : a;
}

// Where `i` picks one of four: 1 in its component, 0 in the others.
vec4 pick(float i) {
    return vec4(equal(vec4(0.0, 1.0, 2.0, 3.0), vec4(i)));
}

// A detail map's normal as a world-space bend for a surface seen from above (the map's u, v along
// world x, z) or from the side (its u along z when `alongZ`, else along x; v up).
vec3 topBend(vec4 map) {
    vec2 t = map.xy * 2.0 - 1.0;
    return vec3(t.x, 0.0, t.y);
}
vec3 sideBend(vec4 map, bool alongZ) {
    vec2 t = map.xy * 2.0 - 1.0;
    return alongZ ? vec3(0.0, t.y, t.x) : vec3(t.x, t.y, 0.0);
}

// `fieldUv`: the terrain's own texture coordinates (0..1 across the field), for the splat map.
// `normal` comes in as the terrain's and goes out bent by the layer maps (when on).
vec3 layeredMaterial(vec3 world, inout vec3 normal, vec2 fieldUv, float coast, float snow, float cell) {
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
    if (!uLayerMaps) {
        return sand * k.x + grass * k.y + rock * k.z + snowColour * k.w;
    }
    // The two strongest layers (a third is rare within the narrow transition band above).
    vec2 first = strongest(k);
    vec2 second = strongest(k * (1.0 - pick(first.x)));
    vec2 topUv = world.xz / uLayerMapScale;
    // Seen from the side where the ground is steep, along the axis it faces most.
    bool alongZ = abs(normal.x) > abs(normal.z);
    vec2 sideUv = vec2(alongZ ? world.z : world.x, world.y) / uLayerMapScale;
    float topWeight = smoothstep(0.55, 0.8, normal.y);
    vec4 firstTop = texture(uLayerMap, vec3(topUv, first.x));
    vec4 firstSide = texture(uLayerMap, vec3(sideUv, first.x));
    vec4 secondTop = texture(uLayerMap, vec3(topUv, second.x));
    vec4 firstMap = mix(firstSide, firstTop, topWeight);
    // Height-based transition between the two by their maps' heights: the higher surface shows
    // through where their weights are close (sand in the cracks of rock, grass between stones).
    float h1 = first.y + firstMap.a * 0.5;
    float h2 = second.y + secondTop.a * 0.5;
    float level = max(h1, h2) - 0.12;
    vec2 blend = max(vec2(h1, h2) - level, 0.0);
    blend /= max(blend.x + blend.y, 1e-4);
    vec3 firstColour = mat4x3(sand, grass, rock, snowColour) * pick(first.x);
    vec3 secondColour = mat4x3(sand, grass, rock, snowColour) * pick(second.x);
    vec3 bend = blend.x * mix(sideBend(firstSide, alongZ), topBend(firstTop), topWeight) +
                blend.y * topBend(secondTop);
    normal = normalize(normal + bend);
    return firstColour * (blend.x * (0.5 + firstMap.b)) + secondColour * (blend.y * (0.5 + secondTop.b));
}
