#include "core/PngStructure.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace terrain::detail {

namespace {

// The chunk walk over any source of `size` bytes; read(at, out, n) copies n bytes from offset at.
template <typename Read>
std::string walkChunks(std::uint64_t size, const Read& read) {
    constexpr std::array<char, 8> kSignature = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    std::array<char, 8> signature{};
    if (size < signature.size() || !read(0, signature.data(), signature.size()) ||
        signature != kSignature) {
        return "";
    }
    std::uint64_t at = signature.size();
    while (true) {
        if (at + 8 > size) {
            return "file ends at byte " + std::to_string(size) + " before the IEND chunk";
        }
        std::array<unsigned char, 8> header{};
        read(at, reinterpret_cast<char*>(header.data()), header.size());
        const std::uint64_t length = (std::uint64_t(header[0]) << 24) |
                                     (std::uint64_t(header[1]) << 16) |
                                     (std::uint64_t(header[2]) << 8) | std::uint64_t(header[3]);
        const std::string type(reinterpret_cast<const char*>(header.data()) + 4, 4);
        // 8 bytes of length and type, the data, 4 bytes of CRC.
        if (at + 12 + length > size) {
            return "file ends at byte " + std::to_string(size) + " inside the " + type +
                   " chunk at byte " + std::to_string(at) + ", which needs " +
                   std::to_string(12 + length) + " bytes";
        }
        if (type == "IEND") {
            return "";
        }
        at += 12 + length;
    }
}

} // namespace

std::string pngStructureProblem(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) {
        return "";
    }
    const auto size = std::uint64_t(in.tellg());
    return walkChunks(size, [&in](std::uint64_t at, char* out, std::size_t n) {
        in.seekg(std::streamoff(at));
        return bool(in.read(out, std::streamsize(n)));
    });
}

std::string pngStructureProblem(std::span<const std::byte> bytes) {
    return walkChunks(bytes.size(), [bytes](std::uint64_t at, char* out, std::size_t n) {
        std::memcpy(out, bytes.data() + at, n);
        return true;
    });
}

} // namespace terrain::detail
