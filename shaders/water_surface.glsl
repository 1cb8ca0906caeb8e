// The modern water's pieces (WaterDesc's detail normals, refraction, foam, microfacet glint),
// each switched by its own uniform so the reference look's path stays the old one.
#include "frame_block.glsl"
#include "scene_depth.glsl"

const float kPi = 3.14159265;

// Two scrolling copies of one tileable normal map (rgb: tangent-space normal, z up; a: the
// ripples' height, for the foam's pattern), at two scales and directions so no repeat shows.
// The foam's pattern is the smaller copy's height, from the same tap: a texture tap is about a
// tenth of a water fragment's cost on a software rasteriser.
uniform bool uDetailNormals;
uniform bool uFoam; // foam (below) reads the same map
uniform sampler2D uDetailNormalMap;
uniform float uDetailScale;    // world units per tile of the first copy
uniform float uDetailStrength; // 0: the Gerstner normal alone
uniform vec2 uDetailOffsetA;   // each copy's scroll, tiles (wrapped on the CPU)
uniform vec2 uDetailOffsetB;

// The second copy is turned (a rotation) and smaller, so the two never line up.
const mat2 kTurnB = mat2(0.8, -0.6, 0.6, 0.8);

vec2 detailUvA(vec2 xz) { return xz / uDetailScale + uDetailOffsetA; }
vec2 detailUvB(vec2 xz) { return kTurnB * xz / (uDetailScale * 0.37) + uDetailOffsetB; }

// The wave normal bent by the ripples. The maps' slopes are added to the surface's (a
// partial-derivative blend), which is exact enough for the gentle slopes water has. They fade
// out with distance (over about 40 tiles) as a filtered normal map would flatten: far off, many
// ripples share a pixel, and their sharp average would show as shimmering rows at the horizon.
// `rippleHeight`: the smaller copy's height here (0..1), the foam's pattern.
vec3 rippledNormal(vec3 n, vec2 xz, float distanceToEye, out float rippleHeight) {
    rippleHeight = 0.0;
    if (!uDetailNormals && !uFoam) {
        return n;
    }
    vec4 mapB = texture(uDetailNormalMap, detailUvB(xz));
    rippleHeight = mapB.a;
    if (!uDetailNormals) {
        return n;
    }
    float strength = uDetailStrength * exp(-distanceToEye / (40.0 * uDetailScale));
    vec2 a = texture(uDetailNormalMap, detailUvA(xz)).rg * 2.0 - 1.0;
    // The turned copy's slope, turned back into world axes.
    vec2 b = transpose(kTurnB) * (mapB.rg * 2.0 - 1.0);
    vec2 slope = (a + b) * strength;
    return normalize(vec3(n.x + slope.x * n.y, n.y, n.z + slope.y * n.y));
}

// The scene behind the water: colour and depth of the frame drawn before it, copied.
uniform bool uRefraction;
uniform sampler2D uSceneColour;
uniform float uRefractionDistortion;
uniform vec3 uAbsorption; // per-channel extinction, times clarity, per world unit

struct Behind {
    vec3 colour; // the scene seen through the surface
    float path;  // world length of the view ray under the water
};

// Looks the scene up where this fragment is, pushed aside by the surface's slope; a sample that
// lands on something in front of the water (a shore) falls back to the straight-through one.
Behind sceneBehind(vec3 n, float surfaceDepth, float surfaceDistance) {
    vec2 screen = gl_FragCoord.xy / uViewport;
    vec2 bent = clamp(screen + n.xz * uRefractionDistortion, vec2(0.001), vec2(0.999));
    float depth = viewDepthOf(texture(uSceneDepth, bent).r);
    if (depth < surfaceDepth) {
        bent = screen;
        depth = viewDepthOf(texture(uSceneDepth, bent).r);
    }
    Behind b;
    b.colour = texture(uSceneColour, bent).rgb;
    b.path = max(depth - surfaceDepth, 0.0) * surfaceDistance / max(surfaceDepth, 1e-6);
    return b;
}

// Foam: in water shallower than uFoamDepth along the shore, and where crests bunch the surface
// (the waves' Jacobian below uFoamCrest); broken up by the ripples' height (rippledNormal's).
uniform float uFoamDepth;
uniform float uFoamCrest;

float foamAmount(float depth, float jacobian, float rippleHeight) {
    if (!uFoam) {
        return 0.0;
    }
    float shore = 1.0 - smoothstep(0.0, uFoamDepth, depth);
    float crest = 1.0 - smoothstep(uFoamCrest - 0.25, uFoamCrest, jacobian);
    float want = max(shore * shore, crest);
    return want * smoothstep(1.0 - want, 1.15 - want, rippleHeight);
}

// Sun glint from a GGX microfacet lobe (Walter et al. 2007), Smith-Schlick visibility and
// Schlick's Fresnel: a tight, very bright lobe that sparkles on the ripples.
uniform bool uMicrofacet;
uniform float uRoughness;

float microfacetGlint(vec3 n, vec3 l, vec3 v, float f0) {
    float nl = dot(n, l);
    if (nl <= 0.0) {
        return 0.0;
    }
    vec3 h = normalize(l + v);
    float nv = max(dot(n, v), 1e-3);
    float nh = max(dot(n, h), 0.0);
    float alpha = uRoughness * uRoughness;
    float a2 = alpha * alpha;
    float d = nh * nh * (a2 - 1.0) + 1.0;
    float distribution = a2 / (kPi * d * d);
    float k = alpha * 0.5;
    float visibility = 1.0 / ((nl * (1.0 - k) + k) * (nv * (1.0 - k) + k));
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(h, v), 0.0), 5.0);
    return distribution * visibility * fresnel * 0.25 * nl;
}
