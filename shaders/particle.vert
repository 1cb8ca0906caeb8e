#version 330 core
// An instanced camera-facing billboard sized in pixels.
layout(location = 0) in vec2 aCorner;   // -0.5..0.5
layout(location = 1) in vec4 aInstance; // world x, y, z, alpha

uniform mat4 uViewProjection;
uniform vec2 uViewport;       // target size, pixels
uniform vec3 uEye;
uniform float uSizeScale;     // pixels times world units: size = uSizeScale / distance ...
uniform float uMinSize;       // ... clamped to [uMinSize, uMaxSize] pixels
uniform float uMaxSize;
uniform float uAspect;        // width / height of the billboard
uniform int uConstantSize;    // 1: uMaxSize pixels at any distance (fog)

out vec2 vUv;
out float vAlpha;
out float vDistance;

void main() {
    vec4 clip = uViewProjection * vec4(aInstance.xyz, 1.0);
    float distanceToEye = distance(uEye, aInstance.xyz);
    float size = uConstantSize != 0 ? uMaxSize : clamp(uSizeScale / max(distanceToEye, 1e-3), uMinSize, uMaxSize);
    vec2 offset = aCorner * vec2(size * uAspect, size) * 2.0 / uViewport;
    gl_Position = clip + vec4(offset * clip.w, 0.0, 0.0);
    vUv = aCorner + 0.5;
    vAlpha = aInstance.w;
    vDistance = distanceToEye;
}
