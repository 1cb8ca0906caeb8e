#version 330 core
// An instanced camera-facing billboard sized in pixels.
layout(location = 0) in vec2 aCorner;   // -0.5..0.5
layout(location = 1) in vec4 aInstance; // world x, y, z, alpha

#include "frame_block.glsl"

uniform float uSizeScale;     // pixels times world units: size = uSizeScale / distance ...
uniform float uMinSize;       // ... clamped to [uMinSize, uMaxSize] pixels
uniform float uMaxSize;
uniform float uAspect;        // width / height of the billboard
uniform bool uWorldSized;     // true: uWorldSize units across, at most uMaxSize pixels (fog)
uniform float uWorldSize;     // billboard diameter in world units when uWorldSized
uniform float uPixelsPerUnit; // pixels per world unit at distance 1 (projection scale)

out vec2 vUv;
out float vAlpha;
out float vDistance;

void main() {
    vec4 clip = uViewProjection * vec4(aInstance.xyz, 1.0);
    float distanceToEye = distance(uEye, aInstance.xyz);
    float near = max(distanceToEye, 1e-3);
    float size = uWorldSized ? min(uMaxSize, uWorldSize * uPixelsPerUnit / near)
                                  : clamp(uSizeScale / near, uMinSize, uMaxSize);
    vec2 offset = aCorner * vec2(size * uAspect, size) * 2.0 / uViewport;
    gl_Position = clip + vec4(offset * clip.w, 0.0, 0.0);
    vUv = aCorner + 0.5;
    vAlpha = aInstance.w;
    vDistance = distanceToEye;
}
