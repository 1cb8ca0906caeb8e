#version 330 core
#include "scene_depth.glsl"

in vec2 vUv;
flat in float vAlpha;
flat in float vFogKeep;
flat in float vViewDepth;

uniform sampler2D uSprite;
uniform vec4 uColour;
// The procedural rain drop (core/ProceduralTextures' rainSprite) worked out here instead of read
// from its sprite: a texture tap is a third of a rain fragment's cost on a software rasteriser.
uniform bool uRainProfile;
// Soft particles: the frame's depth is a texture (the framebuffer has none then), so the
// particle tests itself against it and fades in over uSoftDistance in front of what is behind
// it, instead of cutting a hard line where it meets the terrain or the water.
uniform bool uSoft;
uniform float uSoftDistance;
// Frame pixels per pixel of the target drawn into: 1, or more for a low-resolution layer, whose
// fragments look the depth up at their centres.
uniform vec2 uSceneDepthTexel;

out vec4 fragColour;

// rainSprite's alpha at `uv`: a gaussian across the drop, exp(-6 u^2), times 1 - v^2 along it (u, v
// in -1..1). A streak is one or two pixels wide, where the sprite's mipmaps gave the gaussian's
// mean across it (0.361), so the gaussian fades into its mean as a pixel grows to span the drop.
float rainProfile(vec2 uv) {
    vec2 c = uv * 2.0 - 1.0;
    float across = mix(exp(-6.0 * c.x * c.x), 0.361, clamp(0.5 * fwidth(c.x), 0.0, 1.0));
    return across * (1.0 - c.y * c.y);
}

void main() {
    vec4 sprite = uRainProfile ? vec4(1.0, 1.0, 1.0, rainProfile(vUv)) : texture(uSprite, vUv);
    float alpha = sprite.a * uColour.a * vAlpha;
    if (uSoft) {
        float behind =
            viewDepthOf(texelFetch(uSceneDepth, ivec2(gl_FragCoord.xy * uSceneDepthTexel), 0).r);
        alpha *= clamp((behind - vViewDepth) / uSoftDistance, 0.0, 1.0);
    }
    if (alpha < 0.004) {
        discard;
    }
    // Far particles fade out into the distance fog like everything else. Premultiplied: blended
    // with GL_ONE, GL_ONE_MINUS_SRC_ALPHA, into the frame or into a low-resolution layer alike.
    alpha *= vFogKeep;
    fragColour = vec4(sprite.rgb * uColour.rgb * alpha, alpha);
}
