#version 330 core
#include "lighting.glsl"
#include "fog.glsl"
#include "shadow.glsl"

in vec3 vWorld;
in vec2 vUv;
flat in float vLevel;

uniform sampler2D uHeights;
uniform vec2 uFieldMax;
uniform float uScale;
uniform int uTextured;          // 1: colour + detail textures, 0: height/slope colouring
uniform sampler2D uColour;      // sRGB, stretched once
uniform sampler2D uDetail;      // linear, tiled uDetailLevel times
uniform float uDetailLevel;
uniform float uCoastHeight;
uniform float uSnowHeight;
uniform vec3 uEye;
uniform vec3 uToLight;
uniform vec3 uLightColour;
uniform int uLit;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
uniform int uDebugLevels;       // tint by LOD level

out vec4 fragColour;

// The full-resolution normal at this fragment from the height texture (central differences),
// so shading does not change with the level of detail.
vec3 fieldNormal(vec2 uv) {
    vec2 texel = 1.0 / (uFieldMax + 1.0);
    vec2 at = (uv * uFieldMax + 0.5) * texel;
    float l = texture(uHeights, at - vec2(texel.x, 0.0)).r;
    float r = texture(uHeights, at + vec2(texel.x, 0.0)).r;
    float d = texture(uHeights, at - vec2(0.0, texel.y)).r;
    float u = texture(uHeights, at + vec2(0.0, texel.y)).r;
    return normalize(vec3(l - r, 2.0 * uScale, d - u));
}

vec3 proceduralColour(float height, float slope) {
    vec3 sand = vec3(0.76, 0.70, 0.50);
    vec3 grass = vec3(0.20, 0.42, 0.12);
    vec3 rock = vec3(0.42, 0.38, 0.34);
    vec3 snow = vec3(0.92, 0.94, 0.97);
    vec3 c = mix(sand, grass, smoothstep(uCoastHeight - 0.05, uCoastHeight + 0.15, height));
    c = mix(c, rock, smoothstep(0.35, 0.6, slope));
    c = mix(c, snow, smoothstep(uSnowHeight - 0.1, uSnowHeight + 0.2, height) * (1.0 - smoothstep(0.5, 0.8, slope)));
    return pow(c, vec3(2.2)); // authored in sRGB
}

void main() {
    vec3 n = fieldNormal(vUv);
    vec3 base;
    if (uTextured != 0) {
        // The reference's colour + detail - 0.5, done in sRGB space as it was, then decoded.
        vec3 colour = pow(texture(uColour, vUv).rgb, vec3(1.0 / 2.2));
        vec3 detail = texture(uDetail, vUv * uDetailLevel).rgb;
        base = pow(clamp(colour + detail - 0.5, 0.0, 1.0), vec3(2.2));
    } else {
        base = proceduralColour(vWorld.y, 1.0 - n.y);
    }
    if (uDebugLevels != 0) {
        const vec3 kLevels[6] = vec3[6](vec3(1, 0.2, 0.2), vec3(0.2, 1, 0.2), vec3(0.2, 0.4, 1),
                                        vec3(1, 1, 0.2), vec3(1, 0.2, 1), vec3(0.2, 1, 1));
        base *= kLevels[int(vLevel) % 6];
    }
    vec3 toEye = uEye - vWorld;
    vec3 colour = base;
    if (uLit != 0) {
        float shadow = shadowAmount(vWorld, n, uToLight);
        colour = base * phong(n, uToLight, toEye, uLightColour, uAmbient, uDiffuse, uSpecular, uShininess, shadow);
    }
    fragColour = vec4(applyFog(colour, length(toEye), vWorld.y), 1.0);
}
