#include "render/ShadowUniforms.hpp"

#include "gl/Texture.hpp"
#include "render/TextureUnits.hpp"

#include <terrain/ShadowPass.hpp>

namespace terrain::detail {

ShadowUniforms::ShadowUniforms(const gl::Program& program)
    : m_enabled(program.uniform<bool>("uShadowEnabled"))
    , m_map(program.sampler("uShadowMap"))
    , m_lightViewProjection(program.uniform<glm::mat4>("uLightViewProjection"))
    , m_bias(program.uniform<float>("uShadowBias"))
    , m_slopeBias(program.uniform<float>("uShadowSlopeBias"))
    , m_pcf(program.uniform<bool>("uShadowPcf"))
    , m_pcfRadius(program.uniform<int>("uShadowPcfRadius"))
    , m_strength(program.uniform<float>("uShadowStrength"))
    , m_texel(program.uniform<glm::vec2>("uShadowTexel")) {}

bool ShadowUniforms::usesPcfKernel(const ShadowPass* shadow) {
    return shadow != nullptr && shadow->desc().pcfRadius > 0;
}

void ShadowUniforms::set(const ShadowPass* shadow) const {
    m_map.set(units::kShadowMap);
    m_enabled.set(shadow != nullptr);
    if (shadow == nullptr) {
        return;
    }
    const ShadowDesc& d = shadow->desc();
    m_lightViewProjection.set(shadow->lightViewProjection());
    m_bias.set(d.bias);
    m_slopeBias.set(d.slopeBias);
    m_pcf.set(usesPcfKernel(shadow));
    m_pcfRadius.set(d.pcfRadius);
    m_strength.set(d.strength);
    m_texel.set(glm::vec2(1.0f / float(d.resolution)));
    gl::bindTexture(GL_TEXTURE_2D, shadow->depthTextureName(), units::kShadowMap);
}

} // namespace terrain::detail
