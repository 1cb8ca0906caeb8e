#version 330 core
#include "fog.glsl"
#include "scene_depth.glsl"

in vec2 vUv;
in float vAlpha;
in float vDistance;
in float vViewDepth;

uniform sampler2D uSprite;
uniform vec4 uColour;
// Soft particles: the frame's depth is a texture (the framebuffer has none then), so the
// particle tests itself against it and fades in over uSoftDistance in front of what is behind
// it, instead of cutting a hard line where it meets the terrain or the water.
uniform bool uSoft;
uniform float uSoftDistance;
// Frame pixels per pixel of the target drawn into: 1, or more for a low-resolution layer, whose
// fragments look the depth up at their centres.
uniform vec2 uSceneDepthTexel;

out vec4 fragColour;

void main() {
    vec4 sprite = texture(uSprite, vUv);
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
    alpha *= 1.0 - fogAmount(vDistance, 0.0);
    fragColour = vec4(sprite.rgb * uColour.rgb * alpha, alpha);
}
