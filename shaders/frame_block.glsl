// What every surface pass reads of the view and the frame: one std140 block, filled once per
// view by render/FrameBlock (FrameBlockData there mirrors it member for member; the layout is
// checked against it when each program links) and bound at uniform buffer binding 0.
layout(std140) uniform FrameBlock {
    mat4 uViewProjection;
    vec4 uClipPlane;        // world-space plane; (0, 0, 0, 1) clips nothing
    vec3 uEye;
    float uFogStart;
    vec3 uToLight;          // unit vector toward the sun
    float uFogEnd;
    vec4 uLightPosition;    // xyz: the light's position; w: 1 for a point light, 0 for a sun
    vec3 uLightColour;      // colour times intensity
    float uFogHeightDensity; // 0 = no height fog
    vec3 uFogColour;
    float uFogHeightFalloff;
    bool uLit;              // false: base colour only (the viewer's L key)
    bool uFogEnabled;
    vec2 uViewport;         // target size, pixels
    vec3 uSkyStretch;       // the sky cube's stretch: its sample direction is world / it
    float uHazeDensity;     // aerial perspective's extinction per world unit (0 = none)
    vec4 uAmbientAbove;     // rgb: ambient light on a surface facing up, per unit of ambient
    vec4 uAmbientBelow;     // rgb: the same facing down (a is unused)
};
