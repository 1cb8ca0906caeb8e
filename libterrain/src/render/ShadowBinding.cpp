#include "render/ShadowBinding.hpp"

#include "gl/Texture.hpp"

#include <terrain/ShadowPass.hpp>

namespace terrain::detail {

void bindShadow(const gl::Program& program, const ShadowPass* shadow, GLuint unit) {
    program.set("uShadowMap", int(unit));
    program.set("uShadowEnabled", shadow != nullptr ? 1 : 0);
    if (shadow == nullptr) {
        return;
    }
    const ShadowDesc& d = shadow->desc();
    program.set("uLightViewProjection", shadow->lightViewProjection());
    program.set("uShadowBias", d.bias);
    program.set("uShadowSlopeBias", d.slopeBias);
    program.set("uShadowPcfRadius", d.pcfRadius);
    program.set("uShadowStrength", d.strength);
    program.set("uShadowTexel", glm::vec2(1.0f / float(d.resolution)));
    shadow->depthTexture().bind(unit);
}

} // namespace terrain::detail
