#include "gl/VertexArray.hpp"

namespace terrain::gl {

VertexArray VertexArray::create() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return VertexArray(id);
}

void VertexArray::floatAttribute(GLuint index, GLint components, GLsizei stride, std::size_t offset,
                                 GLuint divisor) const {
    glBindVertexArray(id());
    glEnableVertexAttribArray(index);
    // GL takes buffer offsets as pointers; this cast is the API's convention.
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(index, divisor);
}

} // namespace terrain::gl
