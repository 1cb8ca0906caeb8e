#include "render/PostProcess.hpp"

#include "render/ScissorOff.hpp"
#include "render/TextureUnits.hpp"

#include <cstdint>
#include <string>

namespace terrain::detail {

PostProcess::PostProcess(GlContext& context, const PostDesc& desc)
    : m_context(context)
    , m_desc(desc) {
    desc.validate();
    if (desc.hdr) {
        m_emptyVao = gl::VertexArray::create();
    }
}

namespace {

// An RGBA16F colour and a depth texture of `size` and the framebuffer drawing into both, each
// labelled after `name` so GL messages say which target they are about. Made whole or not at
// all (Error), so a caller swaps it in only once it exists.
struct Target {
    gl::Texture colour;
    gl::Texture depth;
    gl::Framebuffer framebuffer;
};

Target makeTarget(GlContext& context, Extent size, const std::string& name) {
    const std::uint64_t pixels = std::uint64_t(size.width) * std::uint64_t(size.height);
    const std::string remedy = "render a smaller frame (the window or ContextDesc size)";
    Target t;
    t.colour =
        gl::Texture::createStorage2D(size.width, size.height, GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT);
    context.checkAllocation("the " + std::to_string(size.width) + "x" +
                                std::to_string(size.height) + " " + name + " colour",
                            pixels * 8, remedy);
    t.colour.setLabel(name + " colour");
    t.depth = gl::Texture::createDepth(size.width, size.height, false);
    context.checkAllocation("the " + name + " depth", pixels * 4, remedy);
    t.depth.setLabel(name + " depth");
    t.framebuffer = gl::Framebuffer::create();
    t.framebuffer.setLabel(name);
    t.framebuffer.attach(GL_COLOR_ATTACHMENT0, t.colour);
    t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.depth);
    t.framebuffer.checkComplete(name);
    return t;
}

} // namespace

void PostProcess::begin(Extent size) {
    if (!(size == m_size) || !m_hdrTarget) {
        Target frame = makeTarget(m_context, size, "HDR frame");
        gl::Framebuffer colourOnly = gl::Framebuffer::create();
        colourOnly.setLabel("HDR frame colour only");
        colourOnly.attach(GL_COLOR_ATTACHMENT0, frame.colour);
        colourOnly.checkComplete("HDR frame colour only");
        m_hdr = std::move(frame.colour);
        m_depth = std::move(frame.depth);
        m_hdrTarget = std::move(frame.framebuffer);
        m_colourOnly = std::move(colourOnly);
        m_copyTarget = gl::Framebuffer(); // remade at the new size when next asked for
        m_size = size;
    }
    m_hdrTarget.bind();
    glViewport(0, 0, size.width, size.height);
}

void PostProcess::copyScene() {
    if (!m_copyTarget) {
        Target copy = makeTarget(m_context, m_size, "scene behind the water");
        m_copyColour = std::move(copy.colour);
        m_copyDepth = std::move(copy.depth);
        m_copyTarget = std::move(copy.framebuffer);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_hdrTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_copyTarget.id());
    {
        // The whole frame (a scissored blit compiled Mesa's blit programs: 0.03-0.04 s cold).
        const ScissorOff wholeFrame;
        glBlitFramebuffer(0, 0, m_size.width, m_size.height, 0, 0, m_size.width, m_size.height,
                          GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    }
    m_hdrTarget.bind();
}

void PostProcess::bindColourOnly() {
    m_colourOnly.bind();
}

void PostProcess::finish(GLuint output, GLuint particleLayer, const glm::vec4& layerTint) {
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    glViewport(0, 0, m_size.width, m_size.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_FRAMEBUFFER_SRGB); // the pass writes linear colour into sRGB storage
    const PostProgram& p = m_programs.get({{"uFxaa", m_desc.fxaa},
                                           {"uLayered", particleLayer != 0},
                                           {"uAces", m_desc.toneMapping == ToneMapping::Aces}});
    p.program.use();
    p.hdr.set(units::kFrame);
    p.exposure.set(m_desc.exposure);
    p.aces.set(m_desc.toneMapping == ToneMapping::Aces);
    p.fxaa.set(m_desc.fxaa);
    p.texel.set(glm::vec2(1.0f / float(m_size.width), 1.0f / float(m_size.height)));
    p.layered.set(particleLayer != 0);
    p.layer.set(units::kParticleLayer);
    p.layerTint.set(layerTint);
    if (particleLayer != 0) {
        gl::bindTexture(GL_TEXTURE_2D, particleLayer, units::kParticleLayer);
    }
    m_hdr.bind(units::kFrame);
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
}

} // namespace terrain::detail
