#pragma once

#include "gl/Program.hpp"

namespace terrain {
class ShadowPass;
}

namespace terrain::detail {

// The uniforms of shaders/shadow.glsl and shadow_vertex.glsl, resolved in a program that
// includes them.
class ShadowUniforms {
public:
    ShadowUniforms() = default;
    explicit ShadowUniforms(const gl::Program& program);
    // The shadow map on units::kShadowMap, the light's matrix and the biases; or shadows off when
    // `shadow` is null. The program must be current.
    void set(const ShadowPass* shadow) const;
    // The value of the variant bool uShadowPcf for `shadow` (null: shadows off).
    static bool usesPcfKernel(const ShadowPass* shadow);

private:
    gl::Uniform<bool> m_enabled;
    gl::Sampler m_map;
    gl::Uniform<glm::mat4> m_lightViewProjection;
    gl::Uniform<float> m_bias;
    gl::Uniform<float> m_slopeBias;
    gl::Uniform<bool> m_pcf;
    gl::Uniform<int> m_pcfRadius;
    gl::Uniform<float> m_strength;
    gl::Uniform<glm::vec2> m_texel;
};

} // namespace terrain::detail
