#include "core/MemoryReadProxy.hpp"

#include <algorithm>
#include <cstring>

namespace terrain::detail {

MemoryReadProxy::MemoryReadProxy(std::span<const std::byte> bytes)
    : OIIO::Filesystem::IOProxy("", Read)
    , m_bytes(bytes) {}

std::size_t MemoryReadProxy::read(void* out, std::size_t size) {
    const std::size_t got = pread(out, size, m_pos);
    m_pos += std::int64_t(got);
    return got;
}

std::size_t MemoryReadProxy::pread(void* out, std::size_t size, std::int64_t offset) {
    if (offset < 0 || std::uint64_t(offset) >= m_bytes.size()) {
        return 0;
    }
    const std::size_t got = std::min(size, m_bytes.size() - std::size_t(offset));
    std::memcpy(out, m_bytes.data() + offset, got);
    return got;
}

} // namespace terrain::detail
