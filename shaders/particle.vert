#version 330 core
// An instanced camera-facing billboard sized in pixels, or a rain streak along the fall.
layout(location = 0) in vec2 aCorner;   // -0.5..0.5
layout(location = 1) in vec4 aInstance; // world x, y, z, alpha

#include "frame_block.glsl"
#include "fog.glsl"

uniform float uSizeScale;     // pixels times world units: size = uSizeScale / distance ...
uniform float uMinSize;       // ... clamped to [uMinSize, uMaxSize] pixels
uniform float uMaxSize;
uniform float uAspect;        // width / height of the billboard
uniform bool uWorldSized;     // true: uWorldSize units across, at most uMaxSize pixels (fog)
uniform float uWorldSize;     // billboard diameter in world units when uWorldSized
uniform float uPixelsPerUnit; // pixels per world unit at distance 1 (projection scale)
// Streaks: the quad lies along the screen image of the fall direction, as long as the drop's
// size times how much of the fall faces the eye (at most uStreakLength pixels) and as wide as
// size times aspect (at most uStreakWidth pixels; thinner than a pixel, it fades instead).
// Drops nearer than uNearFade fade out, so none sweeps across the view as a bar.
uniform bool uStreaks;
uniform vec3 uStreakDirection; // unit fall direction
uniform float uStreakWidth;
uniform float uStreakLength;
uniform float uNearFade;

// All but vUv are the billboard's, the same at its four corners (worked out from the instance
// alone): flat, so a software rasteriser does not interpolate them per pixel.
out vec2 vUv;
flat out float vAlpha;
flat out float vFogKeep;   // 1 - the distance fog at the billboard's centre
flat out float vViewDepth; // distance along the view axis, for soft particles

void main() {
    vec4 clip = uViewProjection * vec4(aInstance.xyz, 1.0);
    float distanceToEye = distance(uEye, aInstance.xyz);
    float near = max(distanceToEye, 1e-3);
    float size = uWorldSized ? min(uMaxSize, uWorldSize * uPixelsPerUnit / near)
                                  : clamp(uSizeScale / near, uMinSize, uMaxSize);
    vAlpha = aInstance.w;
    vec2 pixels = aCorner * vec2(size * uAspect, size);
    if (uStreaks) {
        vec4 ahead = uViewProjection * vec4(aInstance.xyz + uStreakDirection * (0.05 * near), 1.0);
        vec2 axis = (ahead.xy / max(ahead.w, 1e-6) - clip.xy / max(clip.w, 1e-6)) * uViewport;
        float axisLength = length(axis);
        vec2 along = axisLength > 1e-4 ? axis / axisLength : vec2(0.0, 1.0);
        float facing = length(cross((aInstance.xyz - uEye) / near, uStreakDirection));
        float width = size * uAspect;
        vAlpha *= min(width, 1.0); // a sub-pixel streak covers part of its pixel
        width = clamp(width, 1.0, uStreakWidth);
        float streak = max(min(size * facing, uStreakLength), width);
        pixels = vec2(-along.y, along.x) * (aCorner.x * width) + along * (aCorner.y * streak);
        vAlpha *= smoothstep(0.0, uNearFade, distanceToEye);
    }
    vec2 offset = pixels * 2.0 / uViewport;
    gl_Position = clip + vec4(offset * clip.w, 0.0, 0.0);
    vUv = aCorner + 0.5;
    vFogKeep = 1.0 - fogAmount(distanceToEye, 0.0);
    vViewDepth = clip.w;
}
