#include "render/PostProcess.hpp"

#include "render/TextureUnits.hpp"

#include <string>

namespace terrain::detail {

PostProcess::PostProcess(const PostDesc& desc)
    : m_desc(desc) {
    desc.validate();
    if (desc.hdr) {
        m_program.emplace();
        m_emptyVao = gl::VertexArray::create();
    }
}

namespace {

// An RGBA16F colour and a depth texture of `size` and the framebuffer drawing into both, each
// labelled after `name` so GL messages say which target they are about.
gl::Framebuffer makeTarget(Extent size, const std::string& name, gl::Texture& colour,
                           gl::Texture& depth) {
    colour =
        gl::Texture::createStorage2D(size.width, size.height, GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT);
    colour.setLabel(name + " colour");
    depth = gl::Texture::createDepth(size.width, size.height, false);
    depth.setLabel(name + " depth");
    gl::Framebuffer target = gl::Framebuffer::create();
    target.setLabel(name);
    target.attach(GL_COLOR_ATTACHMENT0, colour);
    target.attach(GL_DEPTH_ATTACHMENT, depth);
    target.checkComplete(name);
    return target;
}

} // namespace

void PostProcess::begin(Extent size) {
    if (!(size == m_size) || !m_hdrTarget) {
        m_hdrTarget = makeTarget(size, "HDR frame", m_hdr, m_depth);
        m_colourOnly = gl::Framebuffer::create();
        m_colourOnly.setLabel("HDR frame colour only");
        m_colourOnly.attach(GL_COLOR_ATTACHMENT0, m_hdr);
        m_colourOnly.checkComplete("HDR frame colour only");
        m_copyTarget = gl::Framebuffer(); // remade at the new size when next asked for
        m_size = size;
    }
    m_hdrTarget.bind();
    glViewport(0, 0, size.width, size.height);
}

void PostProcess::copyScene() {
    if (!m_copyTarget) {
        m_copyTarget = makeTarget(m_size, "scene behind the water", m_copyColour, m_copyDepth);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_hdrTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_copyTarget.id());
    glBlitFramebuffer(0, 0, m_size.width, m_size.height, 0, 0, m_size.width, m_size.height,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    m_hdrTarget.bind();
}

void PostProcess::bindColourOnly() {
    m_colourOnly.bind();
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
