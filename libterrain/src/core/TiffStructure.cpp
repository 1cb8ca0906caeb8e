#include "core/TiffStructure.hpp"

#include "core/ByteReader.hpp"

#include <array>

namespace terrain::detail {

namespace {

enum Tag : std::uint16_t {
    kImageWidth = 256,
    kImageLength = 257,
    kBitsPerSample = 258,
    kSamplesPerPixel = 277,
    kRowsPerStrip = 278,
    kPlanarConfiguration = 284,
    kTileWidth = 322,
};

constexpr std::uint16_t kShort = 3;
constexpr std::uint16_t kLong = 4;
constexpr std::uint64_t kOneStrip = 0xFFFFFFFFu; // RowsPerStrip's default: the whole image

// The file's integers in its own byte order.
struct Reader {
    const ByteReader& bytes;
    bool little;

    bool read(std::uint64_t at, int n, std::uint32_t& out) const {
        return bytes.readUnsigned(at, n, little, out);
    }
};

} // namespace

HeaderClaims tiffStructure(const ByteReader& bytes) {
    HeaderClaims out;
    std::array<unsigned char, 4> magic{};
    if (!bytes.read(0, magic.data(), magic.size())) {
        return out;
    }
    const bool little = magic[0] == 'I' && magic[1] == 'I' && magic[2] == 42 && magic[3] == 0;
    const bool big = magic[0] == 'M' && magic[1] == 'M' && magic[2] == 0 && magic[3] == 42;
    if (!little && !big) {
        return out; // not a classic TIFF (BigTIFF has 43)
    }
    const Reader r{bytes, little};
    std::uint32_t ifd = 0;
    std::uint32_t entries = 0;
    if (!r.read(4, 4, ifd) || !r.read(ifd, 2, entries)) {
        return out;
    }
    std::uint64_t width = 0;
    std::uint64_t height = 0;
    std::uint64_t bits = 1;
    std::uint64_t samples = 1;
    std::uint64_t rowsPerStrip = kOneStrip;
    bool planar = false;
    bool tiled = false;
    for (std::uint32_t k = 0; k < entries; ++k) {
        const std::uint64_t at = std::uint64_t(ifd) + 2 + 12 * std::uint64_t(k);
        std::uint32_t tag = 0;
        std::uint32_t type = 0;
        std::uint32_t count = 0;
        if (!r.read(at, 2, tag) || !r.read(at + 2, 2, type) || !r.read(at + 4, 4, count)) {
            return out;
        }
        if ((type != kShort && type != kLong) || count == 0) {
            continue;
        }
        // The first value: inline when the values fit four bytes, else at the offset given.
        const int size = type == kShort ? 2 : 4;
        std::uint64_t valueAt = at + 8;
        if (std::uint64_t(count) * std::uint64_t(size) > 4) {
            std::uint32_t offset = 0;
            if (!r.read(at + 8, 4, offset)) {
                return out;
            }
            valueAt = offset;
        }
        std::uint32_t value = 0;
        if (!r.read(valueAt, size, value)) {
            continue;
        }
        switch (tag) {
        case kImageWidth:
            width = value;
            break;
        case kImageLength:
            height = value;
            break;
        case kBitsPerSample:
            bits = value;
            break;
        case kSamplesPerPixel:
            samples = value;
            break;
        case kRowsPerStrip:
            rowsPerStrip = value;
            break;
        case kPlanarConfiguration:
            planar = value == 2;
            break;
        case kTileWidth:
            tiled = true;
            break;
        default:
            break;
        }
    }
    if (tiled || rowsPerStrip == kOneStrip || rowsPerStrip <= height) {
        return out;
    }
    const std::uint64_t row = width * (planar ? 1 : samples) * ((bits + 7) / 8);
    out.bufferBytes = rowsPerStrip * row;
    return out;
}

} // namespace terrain::detail
