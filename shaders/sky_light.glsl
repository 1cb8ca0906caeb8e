// The ambient light a surface receives: from the sky above and the ground below (the frame's
// uAmbientAbove and uAmbientBelow, FrameBlock.cpp), blended by how far the normal faces up. Both
// are the light's colour where LightDesc::skyLight is off, so the reference's flat ambient stays.
#include "frame_block.glsl"

vec3 skyAmbient(vec3 normal, float ambient) {
    return ambient * mix(uAmbientBelow.rgb, uAmbientAbove.rgb, 0.5 + 0.5 * normalize(normal).y);
}
