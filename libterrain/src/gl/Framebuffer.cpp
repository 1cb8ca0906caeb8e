#include "gl/Framebuffer.hpp"

#include <terrain/Error.hpp>

#include <cstdio>

namespace terrain::gl {

Framebuffer Framebuffer::create() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return Framebuffer(id);
}

void Framebuffer::attach(GLenum attachment, const Texture& texture) const {
    bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.id(), 0);
}

void Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) const {
    bind();
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer.id());
}

void Framebuffer::checkComplete(const std::string& name) const {
    bind();
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw Error(ErrorCode::Gl,
                    "framebuffer '" + name + "' is not complete: " + framebufferStatusName(status));
    }
}

std::string framebufferStatusName(GLenum status) {
    switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
        return "complete";
    case GL_FRAMEBUFFER_UNDEFINED:
        return "undefined (no default framebuffer)";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "incomplete attachment (an attachment has no storage or a zero size)";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "missing attachment (nothing is attached)";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
        return "incomplete draw buffer (a draw buffer names no attachment)";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
        return "incomplete read buffer (the read buffer names no attachment)";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "unsupported combination of attachment formats";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
        return "incomplete multisample (attachments differ in sample count)";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
        return "incomplete layer targets";
    default:
        return "unknown status 0x" + [status] {
            char text[16];
            std::snprintf(text, sizeof text, "%04X", status);
            return std::string(text);
        }();
    }
}

} // namespace terrain::gl
