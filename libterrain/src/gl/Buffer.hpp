#pragma once

#include "gl/GlHandle.hpp"

#include <cstddef>
#include <span>

namespace terrain::gl {

struct BufferDeleter {
    static constexpr GLenum kLabelType = GL_BUFFER;
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

// A GL buffer object (vertex, index, uniform, transform-feedback ...).
class Buffer : public GlHandle<BufferDeleter> {
public:
    Buffer() = default;
    static Buffer create();
    // Creates a buffer and uploads `bytes` to it through `target` (e.g. GL_ARRAY_BUFFER).
    static Buffer create(GLenum target, std::span<const std::byte> bytes,
                         GLenum usage = GL_STATIC_DRAW);
    template <class T>
    static Buffer create(GLenum target, std::span<const T> data, GLenum usage = GL_STATIC_DRAW) {
        return create(target, std::as_bytes(data), usage);
    }
    // Replaces the whole contents (orphaning the old storage so the driver need not wait).
    void upload(GLenum target, std::span<const std::byte> bytes,
                GLenum usage = GL_STATIC_DRAW) const;
    std::size_t size() const { return m_size; }

private:
    using GlHandle::GlHandle;
    mutable std::size_t m_size = 0;
};

} // namespace terrain::gl
