#include "render/PostProcess.hpp"

#include "render/TextureUnits.hpp"

namespace terrain::detail {

PostProcess::PostProcess(const PostDesc& desc)
    : m_desc(desc) {
    desc.validate();
    if (desc.hdr) {
        m_program.emplace();
        m_emptyVao = gl::VertexArray::create();
    }
}

void PostProcess::begin(Extent size) {
    if (!(size == m_size) || !m_hdrTarget) {
        m_hdr = gl::Texture::createStorage2D(size.width, size.height, GL_RGBA16F, GL_RGBA,
                                             GL_HALF_FLOAT,
                                             {.mipmaps = false, .wrap = GL_CLAMP_TO_EDGE});
        m_hdr.setLabel("HDR frame colour");
        m_depth = gl::Texture::createDepth(size.width, size.height, false);
        m_depth.setLabel("HDR frame depth");
        m_hdrTarget = gl::Framebuffer::create();
        m_hdrTarget.setLabel("HDR frame");
        m_hdrTarget.attach(GL_COLOR_ATTACHMENT0, m_hdr);
        m_hdrTarget.attach(GL_DEPTH_ATTACHMENT, m_depth);
        m_hdrTarget.checkComplete("HDR frame");
        m_size = size;
    }
    m_hdrTarget.bind();
    glViewport(0, 0, size.width, size.height);
}

void PostProcess::finish(GLuint output) {
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    glViewport(0, 0, m_size.width, m_size.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_FRAMEBUFFER_SRGB); // the pass writes linear colour into sRGB storage
    const PostProgram& p = *m_program;
    p.program.use();
    p.hdr.set(units::kFrame);
    p.exposure.set(m_desc.exposure);
    p.aces.set(m_desc.toneMapping == ToneMapping::Aces);
    p.fxaa.set(m_desc.fxaa);
    p.texel.set(glm::vec2(1.0f / float(m_size.width), 1.0f / float(m_size.height)));
    m_hdr.bind(units::kFrame);
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
}

} // namespace terrain::detail
