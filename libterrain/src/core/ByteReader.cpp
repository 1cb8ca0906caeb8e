#include "core/ByteReader.hpp"

#include <array>
#include <cstring>

namespace terrain::detail {

ByteReader::ByteReader(std::span<const std::byte> bytes)
    : m_bytes(bytes)
    , m_size(bytes.size()) {}

ByteReader::ByteReader(const std::filesystem::path& path)
    : m_file(path, std::ios::binary | std::ios::ate)
    , m_inMemory(false) {
    if (m_file) {
        m_size = std::uint64_t(m_file.tellg());
    }
}

bool ByteReader::read(std::uint64_t at, void* out, std::size_t n) const {
    if (at > m_size || n > m_size - at) {
        return false;
    }
    if (n == 0) {
        return true; // `out` may be null then (an empty vector's data())
    }
    if (m_inMemory) {
        std::memcpy(out, m_bytes.data() + at, n);
        return true;
    }
    m_file.clear();
    m_file.seekg(std::streamoff(at));
    return bool(m_file.read(static_cast<char*>(out), std::streamsize(n)));
}

bool ByteReader::readUnsigned(std::uint64_t at, int n, bool littleEndian,
                              std::uint32_t& out) const {
    std::array<unsigned char, 4> b{};
    if (n < 1 || n > 4 || !read(at, b.data(), std::size_t(n))) {
        return false;
    }
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i) {
        v = (v << 8) | b[std::size_t(littleEndian ? n - 1 - i : i)];
    }
    out = v;
    return true;
}

} // namespace terrain::detail
