#include "gl/OffscreenTarget.hpp"

#include <terrain/Error.hpp>

#include <string>

namespace terrain::gl {

void checkTargetSize(Extent size, const char* what) {
    if (size.width < 1 || size.height < 1) {
        throw Error(ErrorCode::InvalidValue,
                    std::string(what) + ": size " + std::to_string(size.width) + "x" +
                        std::to_string(size.height) + " is invalid; both sides must be at least 1");
    }
}

OffscreenTarget::OffscreenTarget(Extent size)
    : m_size(size) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (size.width > maxSize || size.height > maxSize) {
        throw Error(ErrorCode::Gl, "headless framebuffer: size " + std::to_string(size.width) +
                                       "x" + std::to_string(size.height) +
                                       " exceeds the driver's limit of " + std::to_string(maxSize));
    }
    // sRGB storage: renderers enable GL_FRAMEBUFFER_SRGB and shade in linear light (as a window
    // created sRGB-capable does); readPixels returns the encoded bytes.
    m_colour = Renderbuffer::create(GL_SRGB8_ALPHA8, size.width, size.height);
    m_depth = Renderbuffer::create(GL_DEPTH24_STENCIL8, size.width, size.height);
    m_framebuffer = Framebuffer::create();
    m_framebuffer.attach(GL_COLOR_ATTACHMENT0, m_colour);
    m_framebuffer.attach(GL_DEPTH_STENCIL_ATTACHMENT, m_depth);
    m_framebuffer.checkComplete("headless default framebuffer");
    glViewport(0, 0, size.width, size.height);
}

void OffscreenTarget::reset() {
    m_framebuffer.reset();
    m_colour.reset();
    m_depth.reset();
}

} // namespace terrain::gl
