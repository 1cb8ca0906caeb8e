#pragma once

#include "gl/Program.hpp"

#include <terrain/GerstnerWaves.hpp>

namespace terrain {

// The uniforms of shaders/gerstner.glsl (uGerstnerCount and the per-wave arrays), resolved in a
// program that includes it.
class GerstnerUniforms {
public:
    GerstnerUniforms() = default;
    explicit GerstnerUniforms(const gl::Program& program);
    // The waves at time t in seconds; the program must be current. The phases phase - w t are
    // reduced in double here, so the shader's float arguments stay small. Unused array slots are
    // left as they are: the shader loops over uGerstnerCount waves only. Throws Error when
    // waves.validate() does; validate once when the waves change and it never will.
    void set(const GerstnerWaves& waves, double time) const;

private:
    gl::Uniform<int> m_count;
    gl::UniformArray<glm::vec2> m_direction;
    gl::UniformArray<float> m_waveNumber;
    gl::UniformArray<float> m_amplitude;
    gl::UniformArray<float> m_steepness;
    gl::UniformArray<float> m_phase;
};

} // namespace terrain
