#pragma once

#include <OpenImageIO/filesystem.h>

#include <cstddef>
#include <cstdint>
#include <span>

namespace terrain::detail {

// Bytes in memory as an OpenImageIO reader's input. OpenImageIO 2.4's own IOMemReader copies
// past its buffer when a reader asks for bytes beyond the end (an EXR chunk offset that points
// outside the file does it); this one hands back only the bytes that are there.
class MemoryReadProxy final : public OIIO::Filesystem::IOProxy {
public:
    explicit MemoryReadProxy(std::span<const std::byte> bytes);

    const char* proxytype() const override { return "terrain-memory"; }
    std::size_t read(void* out, std::size_t size) override;
    std::size_t pread(void* out, std::size_t size, std::int64_t offset) override;
    std::size_t size() const override { return m_bytes.size(); }

private:
    std::span<const std::byte> m_bytes;
};

} // namespace terrain::detail
