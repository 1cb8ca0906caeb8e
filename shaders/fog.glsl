// Linear distance fog (the reference's start/end) with an optional exponential height term.
// Returns the fog amount: 0 = no fog, 1 = only fog.
#include "frame_block.glsl"

float fogAmount(float distanceToEye, float worldHeight) {
    if (!uFogEnabled) {
        return 0.0;
    }
    float linear = clamp((distanceToEye - uFogStart) / max(uFogEnd - uFogStart, 1e-4), 0.0, 1.0);
    float height = uFogHeightDensity > 0.0
                       ? 1.0 - exp(-uFogHeightDensity * distanceToEye * exp(-uFogHeightFalloff * max(worldHeight, 0.0)))
                       : 0.0;
    return max(linear, height);
}
