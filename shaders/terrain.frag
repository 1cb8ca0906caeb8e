#version 330 core
#include "lighting.glsl"
#include "light.glsl"
#include "shadow.glsl"
#include "terrain_holes.glsl"
#include "terrain_material.glsl"
#include "terrain_normal.glsl"
#include "sky_light.glsl"

in vec3 vWorld;
in vec4 vLightClip;
in vec3 vNormal;
in vec2 vUv;
in float vHole;
flat in float vLevel;
in vec4 vAtmosphere; // atmosphere.glsl's haze and fog: colour * a + rgb

uniform bool uTextured;         // colour + detail textures, or height/slope colouring
uniform sampler2D uColour;      // sampled raw (sRGB-encoded values), stretched once
uniform sampler2D uDetail;      // linear, tiled uDetailLevel times
uniform float uDetailLevel;
uniform float uCoastHeight;
uniform float uSnowHeight;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
// uSpecular > 0 (TerrainDesc::specular): without it the highlight's pow is compiled out, which a
// software rasteriser would run for every fragment of the default terrain, whose specular is 0.
uniform bool uSpecularHighlight;
uniform float uShininess;
uniform bool uDebugLevels;      // tint by LOD level
uniform bool uLayered;          // TerrainDesc::layeredMaterial (without a colour texture)
uniform bool uFragmentNormals;  // TerrainDesc::fragmentNormals

out vec4 fragColour;

// sRGB to linear without pow (a cubic fit, within 0.2% of the exact curve): pow is costly in
// software rasterisers.
vec3 srgbToLinear(vec3 c) {
    return c * (c * (c * 0.305306011 + 0.682171111) + 0.012522878);
}

vec3 proceduralColour(float height, float slope) {
    vec3 sand = vec3(0.76, 0.70, 0.50);
    vec3 grass = vec3(0.20, 0.42, 0.12);
    vec3 rock = vec3(0.42, 0.38, 0.34);
    vec3 snow = vec3(0.92, 0.94, 0.97);
    vec3 c = mix(sand, grass, smoothstep(uCoastHeight - 0.05, uCoastHeight + 0.15, height));
    c = mix(c, rock, smoothstep(0.35, 0.6, slope));
    c = mix(c, snow, smoothstep(uSnowHeight - 0.1, uSnowHeight + 0.2, height) * (1.0 - smoothstep(0.5, 0.8, slope)));
    return srgbToLinear(c); // authored in sRGB
}

void main() {
    if (inHole(vWorld, vHole)) {
        discard;
    }
    vec3 n = uFragmentNormals ? fieldNormalAt(vWorld.xz) : normalize(vNormal);
    vec3 base;
    if (uTextured) {
        // The reference's colour + detail - 0.5, done on the encoded values as it was, then
        // decoded to linear once.
        vec3 colour = texture(uColour, vUv).rgb;
        vec3 detail = texture(uDetail, vUv * uDetailLevel).rgb;
        base = srgbToLinear(clamp(colour + detail - 0.5, 0.0, 1.0));
    } else if (uLayered) {
        base = srgbToLinear(layeredMaterial(vWorld, n, vUv, uCoastHeight, uSnowHeight,
                                            2.0 * max(uSpacing.x, uSpacing.y)));
    } else {
        base = proceduralColour(vWorld.y, 1.0 - n.y);
    }
    if (uDebugLevels) {
        // The level's own colour replaces the surface colour (still lit, so the shape reads):
        // a tint multiplied into green grass left the green level invisible.
        const vec3 kLevels[6] = vec3[6](vec3(0.9, 0.15, 0.15), vec3(0.95, 0.6, 0.1),
                                        vec3(0.9, 0.9, 0.15), vec3(0.2, 0.8, 0.25),
                                        vec3(0.15, 0.55, 0.95), vec3(0.7, 0.25, 0.9));
        base = kLevels[int(vLevel) % 6];
    }
    vec3 toEye = uEye - vWorld;
    vec3 colour = base;
    if (uLit) {
        vec3 toLight = toLightAt(vWorld);
        float shadow = shadowAmount(vLightClip, n, toLight);
        colour = base * phong(n, toLight, toEye, uLightColour, skyAmbient(n, uAmbient), uDiffuse,
                              uSpecularHighlight ? uSpecular : 0.0, uShininess, shadow);
    }
    fragColour = vec4(colour * vAtmosphere.a + vAtmosphere.rgb, 1.0);
}
