#pragma once

#include "gl/GlHandle.hpp"

namespace terrain::gl {

struct RenderbufferDeleter {
    static constexpr GLenum kLabelType = GL_RENDERBUFFER;
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};

// Render-only storage (a colour or depth attachment that is never sampled).
class Renderbuffer : public GlHandle<RenderbufferDeleter> {
public:
    Renderbuffer() = default;
    static Renderbuffer create(GLenum internalFormat, int width, int height);

private:
    using GlHandle::GlHandle;
};

} // namespace terrain::gl
