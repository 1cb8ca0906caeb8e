// The scene's light as surfaces see it: a sun (uLightPosition.w = 0, direction uToLight) or a
// point light at uLightPosition.xyz (w = 1).
#include "frame_block.glsl"

vec3 toLightAt(vec3 world) {
    return uLightPosition.w > 0.5 ? normalize(uLightPosition.xyz - world) : uToLight;
}
