#include "render/LowResolutionLayer.hpp"

#include "render/GlStateGuard.hpp"
#include "render/ScissorOff.hpp"
#include "render/TextureUnits.hpp"

#include <terrain/Error.hpp>
#include <terrain/Log.hpp>

#include <cstdint>
#include <string>

namespace terrain::detail {

LowResolutionLayer::LowResolutionLayer(GlContext& context)
    : m_context(context) {}

bool LowResolutionLayer::resize(Extent frame, int divisor, bool coverageOnly) {
    if (!(frame == m_frame) || divisor != m_divisor || coverageOnly != m_coverageOnly ||
        !m_framebuffer) {
        if (frame == m_failedFrame) {
            return false; // tried and logged already
        }
        const Extent size{(frame.width + divisor - 1) / divisor,
                          (frame.height + divisor - 1) / divisor};
        const GlStateGuard bindings; // checkComplete binds the new framebuffer
        try {
            gl::Texture colour = gl::Texture::createStorage2D(
                size.width, size.height, coverageOnly ? GL_R16F : GL_RGBA16F,
                coverageOnly ? GL_RED : GL_RGBA, GL_HALF_FLOAT);
            if (coverageOnly) { // sampled as (c, c, c, c); the texture is bound on the active unit
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RED);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, GL_RED);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_RED);
            }
            m_context.checkAllocation("the " + std::to_string(size.width) + "x" +
                                          std::to_string(size.height) + " particle layer",
                                      std::uint64_t(size.width) * std::uint64_t(size.height) *
                                          (coverageOnly ? 2 : 8),
                                      "raise weather.fogDownsample");
            colour.setLabel("particle layer");
            gl::Framebuffer framebuffer = gl::Framebuffer::create();
            framebuffer.setLabel("particle layer");
            framebuffer.attach(GL_COLOR_ATTACHMENT0, colour);
            framebuffer.checkComplete("particle layer");
            m_colour = std::move(colour);
            m_framebuffer = std::move(framebuffer);
        } catch (const Error& e) {
            // Per-frame calls never throw: the caller draws at full resolution instead.
            m_failedFrame = frame;
            log(LogLevel::Warning, std::string("fog puffs at full resolution: ") + e.what());
            return false;
        }
        m_frame = frame;
        m_size = size;
        m_divisor = divisor;
        m_coverageOnly = coverageOnly;
    }
    return true;
}

void LowResolutionLayer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glViewport(0, 0, m_size.width, m_size.height);
    const ScissorOff wholeLayer;
    const float transparent[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, transparent);
}

glm::vec2 LowResolutionLayer::framePixelsPerTexel() const {
    return {float(m_frame.width) / float(m_size.width),
            float(m_frame.height) / float(m_size.height)};
}

void LowResolutionLayer::composite(const glm::vec4& tint) {
    // Its program is made only here: a caller blending the layer in a pass of its own (Scene's
    // post pass) never compiles it.
    if (!m_program) {
        if (m_compositeFailed) {
            return;
        }
        try {
            m_program.emplace();
            m_emptyVao = gl::VertexArray::create();
        } catch (const Error& e) {
            m_program.reset();
            m_compositeFailed = true;
            log(LogLevel::Error, std::string("fog puffs not blended: ") + e.what());
            return;
        }
    }
    m_program->program.use();
    m_program->layer.set(units::kFrame);
    m_program->layerTint.set(tint);
    m_colour.bind(units::kFrame);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

} // namespace terrain::detail
