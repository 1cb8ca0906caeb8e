#include "core/PngStructure.hpp"

#include "core/ByteReader.hpp"

#include <array>
#include <cstdint>

namespace terrain::detail {

std::string pngStructureProblem(const ByteReader& bytes) {
    constexpr std::array<char, 8> kSignature = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    std::array<char, 8> signature{};
    const std::uint64_t size = bytes.size();
    if (!bytes.read(0, signature.data(), signature.size()) || signature != kSignature) {
        return "";
    }
    std::uint64_t at = signature.size();
    while (true) {
        std::array<unsigned char, 8> header{};
        if (!bytes.read(at, header.data(), header.size())) {
            return "file ends at byte " + std::to_string(size) + " before the IEND chunk";
        }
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

} // namespace terrain::detail
