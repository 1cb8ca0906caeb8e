#pragma once

#include "gl/GlHandle.hpp"

namespace terrain::gl {

struct VertexArrayDeleter {
    static constexpr GLenum kLabelType = GL_VERTEX_ARRAY;
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

// A vertex array object: the attribute layout of one mesh.
class VertexArray : public GlHandle<VertexArrayDeleter> {
public:
    VertexArray() = default;
    static VertexArray create();
    void bind() const { glBindVertexArray(id()); }
    // Float attribute `index` of `components` floats read from the buffer bound to
    // GL_ARRAY_BUFFER at `offset` bytes with `stride`; `divisor` > 0 makes it per instance.
    void floatAttribute(GLuint index, GLint components, GLsizei stride, std::size_t offset,
                        GLuint divisor = 0) const;

private:
    using GlHandle::GlHandle;
};

} // namespace terrain::gl
