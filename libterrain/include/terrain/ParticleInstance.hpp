#pragma once

namespace terrain {

// One particle as the renderer uploads it: 16 bytes, tightly packed, so an array of these is a
// ready instanced vertex buffer (one vec4 attribute, stride 16, divisor 1, or GL_POINTS).
struct ParticleInstance {
    float x = 0.0f; // world position, units
    float y = 0.0f;
    float z = 0.0f;
    float alpha = 1.0f; // opacity multiplier in [0, 1] (rain: always 1; fog: fade over life)
};

static_assert(sizeof(ParticleInstance) == 4 * sizeof(float), "ParticleInstance must stay packed");

} // namespace terrain
