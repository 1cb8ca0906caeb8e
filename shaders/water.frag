#version 330 core
#include "lighting.glsl"
#include "light.glsl"
#include "shadow.glsl"
#include "sky_light.glsl"
#include "water_surface.glsl"

in vec3 vWorld;
in vec4 vLightClip;
in vec3 vNormal;
in vec2 vUv;
in float vJacobian;
in vec4 vAtmosphere; // atmosphere.glsl's haze and fog: colour * a + rgb

uniform sampler2D uTexture;
uniform samplerCube uSky; // reflected where the planar reflection has nothing
uniform sampler2D uReflection;
uniform bool uHaveReflection;
uniform vec3 uTint;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
uniform float uTerrainReflection;
uniform float uSkyReflection;
uniform bool uFresnel;
uniform float uFresnelF0;
uniform float uDistortion;
uniform bool uDepthEffects;
uniform vec3 uShallowTint;
uniform float uDepthFalloff;
uniform float uClarity;
uniform float uLevel;
uniform sampler2D uTerrainHeights; // the terrain's R32F world heights
uniform vec2 uTerrainFieldMax;     // (width - 1, height - 1)
uniform vec2 uTerrainOrigin;       // world (x, z) of sample (0, 0)
uniform vec2 uTerrainSpacing;      // world distance between samples along x and z

// Water depth under a world (x, z): rest level minus the terrain there. Off the terrain the
// ground continues at the border's height (the clamp), so there is no seam at the field's edge.
float depthBelow(vec2 xz) {
    vec2 g = clamp((xz - uTerrainOrigin) / uTerrainSpacing, vec2(0.0), uTerrainFieldMax);
    float ground = texture(uTerrainHeights, (g + 0.5) / (uTerrainFieldMax + 1.0)).r;
    return max(uLevel - ground, 0.0);
}

out vec4 fragColour;

void main() {
    vec3 toEye = uEye - vWorld;
    float rippleHeight;
    vec3 n = rippledNormal(normalize(vNormal), vWorld.xz, length(toEye), rippleHeight);
    vec3 v = normalize(toEye);
    // Refraction sees the scene behind the surface; the ray's length under the water and the
    // depth it reaches come from the scene's depth, or else from the terrain's heights.
    Behind behind;
    float depth = 1e4;
    if (uRefraction) {
        behind = sceneBehind(n, 1.0 / gl_FragCoord.w, length(toEye));
        depth = behind.path * max(v.y, 0.0);
    } else if (uDepthEffects) {
        depth = depthBelow(vWorld.xz);
    }
    vec3 tint = mix(uShallowTint, uTint, 1.0 - exp(-depth * uDepthFalloff));
    vec3 base = texture(uTexture, vUv).rgb * tint;
    // How much of what lies behind the water its depth hides: the blend's alpha without
    // refraction (the terrain drawn before shows through, undistorted), the in-scattered share
    // with it.
    float opacity = 1.0 - exp(-depth * uClarity);
    vec3 lit = base;
    vec3 toLight = toLightAt(vWorld); // unit length
    float shadow = 0.0;
    if (uLit) {
        shadow = shadowAmount(vLightClip, n, toLight);
        lit = base * phong(n, toLight, toEye, uLightColour, skyAmbient(n, uAmbient), uDiffuse, 0.0,
                           uShininess, shadow);
        if (!uMicrofacet) {
            // The highlight is the light's colour, not the water's.
            vec3 r = reflect(-toLight, n);
            float highlight = pow(max(dot(v, r), 0.0), uShininess) * (1.0 - shadow);
            lit += uLightColour * uSpecular * highlight;
        }
    }
    vec3 body = lit;
    if (uRefraction) {
        // Beer-Lambert: the scene behind loses light per channel along the path, and the water's
        // own lit colour scatters in as much as the path hides.
        vec3 transmitted = exp(-uAbsorption * uClarity * behind.path);
        body = behind.colour * transmitted + lit * opacity;
    }

    // Sky: the cube map along the reflected view vector. Terrain: the planar reflection, looked
    // up where this fragment is on screen (mirrored vertically), nudged by the wave normal.
    vec3 sky = texture(uSky, reflect(-v, n)).rgb;
    vec3 reflected = sky;
    if (uHaveReflection) {
        vec2 screen = gl_FragCoord.xy / uViewport;
        vec2 lookup = clamp(vec2(screen.x, 1.0 - screen.y) + n.xz * uDistortion, 0.001, 0.999);
        vec4 terrain = texture(uReflection, lookup);
        reflected = mix(sky, terrain.rgb, terrain.a * uTerrainReflection);
    }
    // How much is reflected: the sky strength looking straight down, rising with Schlick's
    // Fresnel term to all of it at grazing angles (or the reference's fixed half).
    float cosView = max(dot(n, v), 0.0);
    float fresnel = uFresnelF0 + (1.0 - uFresnelF0) * pow(1.0 - cosView, 5.0);
    float amount = uFresnel ? mix(uSkyReflection, 1.0, fresnel) : 0.5;
    vec3 colour = mix(body, reflected, amount);
    if (uLit && uMicrofacet) {
        colour += uLightColour * uSpecular * (1.0 - shadow) *
                  microfacetGlint(n, toLight, v, uFresnelF0);
    }
    float foam = foamAmount(depth, vJacobian, rippleHeight);
    if (foam > 0.0) {
        float lambert = uLit ? max(dot(n, toLight), 0.0) : 1.0;
        vec3 foamLit = uLit ? skyAmbient(n, uAmbient) + uLightColour * ((1.0 - shadow) * uDiffuse * lambert)
                            : vec3(1.0);
        colour = mix(colour, 0.9 * foamLit, foam);
    }
    // Reflected light is not see-through: the reflected share stays opaque. Refracted water
    // composes the scene behind itself, so it is opaque too.
    float alpha = uRefraction ? 1.0 : mix(opacity, 1.0, amount);
    fragColour = vec4(colour * vAtmosphere.a + vAtmosphere.rgb, alpha);
}
