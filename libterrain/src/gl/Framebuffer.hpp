#pragma once

#include "gl/GlHandle.hpp"
#include "gl/Renderbuffer.hpp"
#include "gl/Texture.hpp"

#include <string>

namespace terrain::gl {

struct FramebufferDeleter {
    static constexpr GLenum kLabelType = GL_FRAMEBUFFER;
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};

// A framebuffer object. Attach, then checkComplete() before drawing into it.
class Framebuffer : public GlHandle<FramebufferDeleter> {
public:
    Framebuffer() = default;
    static Framebuffer create();
    void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id()); }
    void attach(GLenum attachment, const Texture& texture) const;
    void attach(GLenum attachment, const Renderbuffer& renderbuffer) const;
    // Throws Error naming the framebuffer (`name`) and the status in words when incomplete.
    void checkComplete(const std::string& name) const;

private:
    using GlHandle::GlHandle;
};

// GL_FRAMEBUFFER_* status as readable text, e.g. "incomplete attachment".
std::string framebufferStatusName(GLenum status);

} // namespace terrain::gl
