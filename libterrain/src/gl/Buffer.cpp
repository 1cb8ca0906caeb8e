#include "gl/Buffer.hpp"

namespace terrain::gl {

Buffer Buffer::create() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return Buffer(id);
}

Buffer Buffer::create(GLenum target, std::span<const std::byte> bytes, GLenum usage) {
    Buffer buffer = create();
    buffer.upload(target, bytes, usage);
    return buffer;
}

void Buffer::upload(GLenum target, std::span<const std::byte> bytes, GLenum usage) const {
    glBindBuffer(target, id());
    glBufferData(target, GLsizeiptr(bytes.size()), bytes.empty() ? nullptr : bytes.data(), usage);
    m_size = bytes.size();
}

} // namespace terrain::gl
