#pragma once

#include "gl/Program.hpp"

#include <terrain/GerstnerWaves.hpp>

namespace terrain {

// Sets the uniforms that shaders/gerstner.glsl reads (uGerstnerCount, uGerstnerDirection,
// uGerstnerWaveNumber, uGerstnerAmplitude, uGerstnerSteepness, uGerstnerPhase) for time t in
// seconds. Makes `program` current (glUniform writes to the current program). The phases
// phase - w t are reduced in double here, so the shader's float arguments stay small. Unused
// array slots are left as they are: the shader loops over uGerstnerCount waves only.
// Throws Error when waves.validate() does; validate once when the waves change and it never will.
void setGerstnerUniforms(const gl::Program& program, const GerstnerWaves& waves, double time);

} // namespace terrain
