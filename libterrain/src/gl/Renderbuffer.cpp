#include "gl/Renderbuffer.hpp"

namespace terrain::gl {

Renderbuffer Renderbuffer::create(GLenum internalFormat, int width, int height) {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    glBindRenderbuffer(GL_RENDERBUFFER, id);
    glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
    return Renderbuffer(id);
}

} // namespace terrain::gl
