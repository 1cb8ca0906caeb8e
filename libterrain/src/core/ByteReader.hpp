#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>

namespace terrain::detail {

// Random reads from a file or from bytes in memory, for the checks that walk a file's structure
// before a third-party decoder sees it (PngStructure, ExrStructure): one walk serves both
// Image::load and Image::loadFromMemory.
class ByteReader {
public:
    explicit ByteReader(std::span<const std::byte> bytes);
    // An unreadable file reads as empty: the decoder that runs next reports why.
    explicit ByteReader(const std::filesystem::path& path);

    std::uint64_t size() const { return m_size; }
    // Copies n bytes from offset `at`; false (and nothing copied) when they pass the end.
    bool read(std::uint64_t at, void* out, std::size_t n) const;
    // An unsigned integer of n bytes (1 to 4) at `at`, little- or big-endian as the format stores
    // it; false (out untouched) when the bytes pass the end.
    bool readUnsigned(std::uint64_t at, int n, bool littleEndian, std::uint32_t& out) const;

private:
    std::span<const std::byte> m_bytes;
    mutable std::ifstream m_file;
    std::uint64_t m_size = 0;
    bool m_inMemory = true;
};

} // namespace terrain::detail
