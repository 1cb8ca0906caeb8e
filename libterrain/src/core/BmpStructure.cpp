#include "core/BmpStructure.hpp"

#include "core/ByteReader.hpp"

#include <array>
#include <cstdlib>
#include <string>

namespace terrain::detail {

namespace {

constexpr std::uint64_t kFileHeaderBytes = 14;
constexpr std::uint32_t kCoreHeaderBytes = 12; // BITMAPCOREHEADER: 16-bit width and height
constexpr std::uint32_t kInfoHeaderBytes = 40; // BITMAPINFOHEADER and every later version

// n (2 or 4) bytes at `at`: BMP stores its integers little-endian.
bool readField(const ByteReader& bytes, std::uint64_t at, int n, std::uint32_t& out) {
    return bytes.readUnsigned(at, n, true, out);
}

} // namespace

HeaderClaims bmpStructure(const ByteReader& bytes) {
    HeaderClaims out;
    std::array<unsigned char, 2> magic{};
    if (!bytes.read(0, magic.data(), magic.size()) || magic[0] != 'B' || magic[1] != 'M') {
        return out; // not a BMP
    }
    std::uint32_t dibBytes = 0;
    if (!readField(bytes, kFileHeaderBytes, 4, dibBytes)) {
        out.problem = "its BMP file header ends before the DIB header's size (" +
                      std::to_string(bytes.size()) + " bytes)";
        return out;
    }
    const bool core = dibBytes == kCoreHeaderBytes;
    if (!core && dibBytes < kInfoHeaderBytes) {
        out.problem = "its BMP DIB header claims " + std::to_string(dibBytes) +
                      " bytes, which is no known header (12, or 40 and more)";
        return out;
    }
    const std::uint64_t at = kFileHeaderBytes + 4;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    const int field = core ? 2 : 4;
    if (!readField(bytes, at, field, width) ||
        !readField(bytes, at + std::uint64_t(field), field, height)) {
        out.problem = "its BMP DIB header ends before the image size (" +
                      std::to_string(bytes.size()) + " bytes)";
        return out;
    }
    // BITMAPINFOHEADER's sizes are signed: a negative height means rows stored top-down.
    const std::int64_t w = core ? std::int64_t(width) : std::int64_t(std::int32_t(width));
    const std::int64_t h = core ? std::int64_t(height) : std::int64_t(std::int32_t(height));
    if (w <= 0 || h == 0) {
        out.problem =
            "its BMP header gives a size of " + std::to_string(w) + "x" + std::to_string(h);
        return out;
    }
    // What OpenImageIO's reader trusts without checking: run-length encoding of the depth it
    // is made for (RLE8 of a 24-bit image made it read far past its buffer), one of the depths
    // BMP has, and a palette no larger than an 8-bit index reaches.
    std::uint32_t bits = 0;
    std::uint32_t compression = 0;
    std::uint32_t colours = 0;
    const std::uint64_t fields = kFileHeaderBytes + 4 + (core ? 6 : 10);
    const bool readable = readField(bytes, fields, 2, bits) &&
                          (core || (readField(bytes, fields + 2, 4, compression) &&
                                    readField(bytes, fields + 18, 4, colours)));
    if (!readable) {
        out.problem = "its BMP DIB header ends before the pixel format (" +
                      std::to_string(bytes.size()) + " bytes)";
        return out;
    }
    constexpr std::uint32_t kRle8 = 1;
    constexpr std::uint32_t kRle4 = 2;
    if (bits != 1 && bits != 4 && bits != 8 && bits != 16 && bits != 24 && bits != 32) {
        out.problem = "its BMP header gives " + std::to_string(bits) +
                      " bits a pixel (1, 4, 8, 16, 24 or 32)";
        return out;
    }
    if ((compression == kRle8 && bits != 8) || (compression == kRle4 && bits != 4)) {
        out.problem = "its BMP header gives run-length encoding " +
                      std::string(compression == kRle8 ? "RLE8" : "RLE4") + " for " +
                      std::to_string(bits) + "-bit pixels";
        return out;
    }
    if (colours > 256) {
        out.problem = "its BMP header gives a palette of " + std::to_string(colours) +
                      " colours (at most 256)";
        return out;
    }
    out.bufferBytes = std::uint64_t(w) * std::uint64_t(std::llabs(h)) * 4;
    return out;
}

} // namespace terrain::detail
