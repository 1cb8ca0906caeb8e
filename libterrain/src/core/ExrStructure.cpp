#include "core/ExrStructure.hpp"

#include "core/ByteReader.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

namespace terrain::detail {

namespace {

// The version field's flags (OpenEXR file layout, "Version Field").
constexpr std::uint32_t kTiled = 0x200;
constexpr std::uint32_t kLongNames = 0x400;
constexpr std::uint32_t kDeep = 0x800;
constexpr std::uint32_t kMultipart = 0x1000;
// A channel list this long would name thousands of channels: no height image has them.
constexpr std::int32_t kMaxChannelListBytes = 1 << 16;

// Sums and products of header values saturate here rather than wrap: any of them above the
// file's size is already an answer.
constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max() / 4;

std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > kSaturated / a) {
        return kSaturated;
    }
    return a * b;
}

std::uint64_t ceilDiv(std::uint64_t a, std::uint64_t b) {
    return a / b + (a % b != 0 ? 1 : 0);
}

// OpenEXR stores integers little-endian.
std::int32_t int32At(const unsigned char* bytes) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) {
        v = (v << 8) | bytes[i];
    }
    std::int32_t s = 0;
    std::memcpy(&s, &v, sizeof s);
    return s;
}

// Scan lines one chunk holds, by compression (OpenEXR's "Compression" table).
std::optional<std::uint64_t> linesPerBlock(unsigned char compression) {
    constexpr std::array<std::uint64_t, 10> kLines = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    if (compression >= kLines.size()) {
        return std::nullopt;
    }
    return kLines[compression];
}

// The sizes of OpenEXR 3.1's fixed-size attribute types (ImfStandardAttributes and
// ImfAttribute.cpp's type list); the others (chlist, string, stringvector, floatvector, preview,
// and types OpenEXR does not know, read as opaque bytes) take their size from the file.
std::optional<std::int32_t> fixedSize(const std::string& type) {
    struct Fixed {
        const char* type;
        std::int32_t size;
    };
    static constexpr Fixed kFixed[] = {
        {"box2i", 16},   {"box2f", 16},    {"compression", 1}, {"deepImageState", 1},
        {"double", 8},   {"envmap", 1},    {"float", 4},       {"int", 4},
        {"keycode", 28}, {"lineOrder", 1}, {"m33f", 36},       {"m33d", 72},
        {"m44f", 64},    {"m44d", 128},    {"rational", 8},    {"tiledesc", 9},
        {"timecode", 8}, {"v2i", 8},       {"v2f", 8},         {"v2d", 16},
        {"v3i", 12},     {"v3f", 12},      {"v3d", 24},        {"chromaticities", 32},
    };
    for (const Fixed& f : kFixed) {
        if (type == f.type) {
            return f.size;
        }
    }
    return std::nullopt;
}

struct Part {
    std::optional<std::array<std::int32_t, 4>> dataWindow;
    std::uint64_t pixelBytes = 0; // one pixel of every channel, in the file's types
    std::uint64_t lines = 1;      // per block, from the compression
    std::optional<std::array<std::uint32_t, 2>> tile;
    std::optional<std::int32_t> chunkCount;
    bool deep = false;
};

class HeaderWalk {
public:
    explicit HeaderWalk(const ByteReader& bytes)
        : m_bytes(bytes) {}

    ExrStructure run() {
        std::array<unsigned char, 8> start{};
        if (!m_bytes.read(0, start.data(), start.size())) {
            return {};
        }
        if (!(start[0] == 0x76 && start[1] == 0x2f && start[2] == 0x31 && start[3] == 0x01)) {
            return {};
        }
        const std::uint32_t version = std::uint32_t(start[4]) | (std::uint32_t(start[5]) << 8) |
                                      (std::uint32_t(start[6]) << 16) |
                                      (std::uint32_t(start[7]) << 24);
        if ((version & 0xff) != 2 ||
            (version & ~(0xffu | kTiled | kLongNames | kDeep | kMultipart)) != 0) {
            return fail("version field " + std::to_string(version) +
                        " is not OpenEXR 2's (version 2 and its tiled, long-name, deep and "
                        "multi-part flags)");
        }
        if ((version & kDeep) != 0) {
            return fail("it holds deep data (samples per pixel), not an image");
        }
        m_maxName = (version & kLongNames) != 0 ? 255 : 31;
        m_at = 8;
        std::vector<Part> parts;
        do {
            Part part;
            if ((version & kTiled) != 0 && (version & kMultipart) == 0) {
                part.tile = std::array<std::uint32_t, 2>{0, 0}; // the tiles attribute fills it
            }
            if (!readHeader(part)) {
                return m_result;
            }
            parts.push_back(part);
            // A multi-part file ends its list of headers with an empty one: a lone 0 byte.
        } while ((version & kMultipart) != 0 && !atHeaderListEnd());
        if (!m_result.problem.empty()) {
            return m_result;
        }
        std::uint64_t chunks = 0;
        for (const Part& part : parts) {
            if (part.deep) {
                return fail("a part holds deep data (samples per pixel), not an image");
            }
            // Both terms at most kSaturated, so the sum cannot wrap.
            chunks = std::min(kSaturated, chunks + std::min(chunkCount(part), kSaturated));
            if (!m_result.problem.empty()) {
                return m_result;
            }
        }
        // Each chunk has an 8-byte entry in the offset tables that follow the headers.
        const std::uint64_t tableBytes = times(chunks, 8);
        if (m_at + tableBytes > m_bytes.size()) {
            return fail("the file ends at byte " + std::to_string(m_bytes.size()) +
                        ", inside the table of " + std::to_string(chunks) +
                        " chunk offsets its headers need (" + std::to_string(tableBytes) +
                        " bytes from byte " + std::to_string(m_at) + ")");
        }
        return m_result;
    }

private:
    ExrStructure fail(std::string problem) {
        m_result.problem = std::move(problem);
        return m_result;
    }

    // A NUL-terminated name at m_at of at most m_maxName characters; nullopt after a failure.
    std::optional<std::string> readName(const char* what) {
        std::string name;
        while (true) {
            char c = 0;
            if (!m_bytes.read(m_at, &c, 1)) {
                fail("the file ends at byte " + std::to_string(m_bytes.size()) +
                     " inside a header's " + what);
                return std::nullopt;
            }
            ++m_at;
            if (c == '\0') {
                return name;
            }
            if (name.size() == m_maxName) {
                fail(std::string("a header's ") + what + " at byte " +
                     std::to_string(m_at - name.size() - 1) + " is longer than " +
                     std::to_string(m_maxName) + " characters");
                return std::nullopt;
            }
            name += c;
        }
    }

    bool atHeaderListEnd() {
        char c = 1;
        if (m_bytes.read(m_at, &c, 1) && c == '\0') {
            ++m_at;
            return true;
        }
        return false;
    }

    // Reads one header's attributes up to its terminating empty name; false after a failure.
    bool readHeader(Part& part) {
        while (true) {
            const std::optional<std::string> name = readName("attribute name");
            if (!name) {
                return false;
            }
            if (name->empty()) {
                return true;
            }
            const std::optional<std::string> type = readName("attribute type");
            if (!type) {
                return false;
            }
            std::array<unsigned char, 4> sizeBytes{};
            if (!m_bytes.read(m_at, sizeBytes.data(), sizeBytes.size())) {
                fail("the file ends at byte " + std::to_string(m_bytes.size()) +
                     " inside the size of attribute '" + *name + "'");
                return false;
            }
            m_at += 4;
            const std::int32_t size = int32At(sizeBytes.data());
            if (size < 0 || m_at + std::uint64_t(size) > m_bytes.size()) {
                fail("attribute '" + *name + "' (" + *type + ") claims " + std::to_string(size) +
                     " bytes at byte " + std::to_string(m_at) + ", and the file has " +
                     std::to_string(m_bytes.size() - m_at) + " after it");
                return false;
            }
            if (!readValue(*name, *type, size, part)) {
                return false;
            }
            m_at += std::uint64_t(size);
        }
    }

    // The values whose claims a decoder sizes buffers from; other attributes are skipped.
    bool readValue(const std::string& name, const std::string& type, std::int32_t size,
                   Part& part) {
        // OpenEXR reads a value of a known fixed-size type by its type, whatever the size says:
        // a size that disagrees would put its reader and this walk at different bytes.
        if (const std::optional<std::int32_t> fixed = fixedSize(type); fixed && size != *fixed) {
            fail("attribute '" + name + "' (" + type + ") is " + std::to_string(size) +
                 " bytes, not " + std::to_string(*fixed));
            return false;
        }
        if (type == "floatvector" && size % 4 != 0) {
            fail("attribute '" + name + "' (floatvector) is " + std::to_string(size) +
                 " bytes, not a whole number of floats");
            return false;
        }
        const bool needed = type == "box2i" || type == "chlist" || type == "compression" ||
                            type == "tiledesc" || type == "preview" || type == "stringvector" ||
                            (name == "chunkCount" && type == "int") ||
                            (name == "type" && type == "string");
        if (!needed) {
            return true;
        }
        if (type == "chlist" && size > kMaxChannelListBytes) {
            fail("attribute '" + name + "' lists channels in " + std::to_string(size) +
                 " bytes, more than " + std::to_string(kMaxChannelListBytes));
            return false;
        }
        if (type == "stringvector") {
            return checkStrings(name, size);
        }
        // The other values are a few bytes, the channel list at most kMaxChannelListBytes; a
        // preview is read for its width and height only.
        const std::size_t wanted =
            type == "preview" ? std::min<std::size_t>(std::size_t(size), 8) : std::size_t(size);
        std::vector<unsigned char> value(wanted, 0);
        m_bytes.read(m_at, value.data(), value.size());
        const auto at = [&value](std::size_t offset) { return int32At(value.data() + offset); };
        if (type == "box2i") {
            if (name == "dataWindow") {
                part.dataWindow = std::array<std::int32_t, 4>{at(0), at(4), at(8), at(12)};
            }
        } else if (type == "compression") {
            const std::optional<std::uint64_t> lines = linesPerBlock(value[0]);
            if (!lines) {
                fail("compression " + std::to_string(value[0]) + " is not one OpenEXR knows");
                return false;
            }
            part.lines = *lines;
        } else if (type == "tiledesc") {
            part.tile = std::array<std::uint32_t, 2>{std::uint32_t(at(0)), std::uint32_t(at(4))};
        } else if (type == "chlist") {
            return readChannels(name, value, part);
        } else if (type == "preview") {
            if (size < 8) {
                fail("attribute '" + name + "' (preview) is " + std::to_string(size) +
                     " bytes, not 8 or more");
                return false;
            }
            const std::uint64_t width = std::uint32_t(at(0));
            const std::uint64_t height = std::uint32_t(at(4));
            if (times(times(width, height), 4) != std::uint64_t(size) - 8) {
                fail("attribute '" + name + "' claims a " + std::to_string(width) + "x" +
                     std::to_string(height) + " RGBA preview in " + std::to_string(size - 8) +
                     " bytes");
                return false;
            }
        } else if (name == "chunkCount") {
            part.chunkCount = at(0);
        } else if (name == "type") {
            const std::string kind(value.begin(), value.end());
            part.deep = kind.rfind("deep", 0) == 0;
            if (kind == "tiledimage") {
                part.tile = part.tile.value_or(std::array<std::uint32_t, 2>{0, 0});
            }
        }
        return true;
    }

    // A string vector: int32 length and that many bytes, to the attribute's end. OpenEXR sizes
    // each string from its length before reading it.
    bool checkStrings(const std::string& name, std::int32_t size) {
        const std::uint64_t end = m_at + std::uint64_t(size);
        for (std::uint64_t at = m_at; at < end;) {
            std::array<unsigned char, 4> lengthBytes{};
            if (at + 4 > end || !m_bytes.read(at, lengthBytes.data(), lengthBytes.size())) {
                fail("attribute '" + name + "' (stringvector) ends inside a string's length");
                return false;
            }
            const std::int32_t length = int32At(lengthBytes.data());
            if (length < 0 || at + 4 + std::uint64_t(length) > end) {
                fail("attribute '" + name + "' claims a string of " + std::to_string(length) +
                     " bytes, past its own end");
                return false;
            }
            at += 4 + std::uint64_t(length);
        }
        return true;
    }

    // A channel list: name, int32 pixel type, 4 bytes of flags, int32 x and y sampling; a lone
    // NUL ends it.
    bool readChannels(const std::string& name, const std::vector<unsigned char>& value,
                      Part& part) {
        const auto int32 = [&value](std::size_t offset) { return int32At(value.data() + offset); };
        std::size_t at = 0;
        std::uint64_t pixelBytes = 0;
        while (at < value.size() && value[at] != 0) {
            const auto end = std::find(value.begin() + std::ptrdiff_t(at), value.end(), 0);
            const std::size_t nameEnd = std::size_t(end - value.begin());
            if (nameEnd + 1 + 16 > value.size()) {
                fail("attribute '" + name + "' ends inside a channel");
                return false;
            }
            const std::int32_t pixelType = int32(nameEnd + 1);
            const std::int32_t xSampling = int32(nameEnd + 9);
            const std::int32_t ySampling = int32(nameEnd + 13);
            const std::string channel(value.begin() + std::ptrdiff_t(at), end);
            if (pixelType < 0 || pixelType > 2) {
                fail("channel '" + channel + "' has pixel type " + std::to_string(pixelType) +
                     " (0 uint, 1 half and 2 float are OpenEXR's)");
                return false;
            }
            if (xSampling < 1 || ySampling < 1) {
                fail("channel '" + channel + "' has sampling " + std::to_string(xSampling) + "x" +
                     std::to_string(ySampling) + "; 1 or more each way is needed");
                return false;
            }
            pixelBytes += pixelType == 1 ? 2 : 4;
            at = nameEnd + 17;
        }
        // OpenEXR reads channels up to the list's NUL, not to the attribute's size: the two
        // must agree.
        if (at + 1 != value.size()) {
            fail("attribute '" + name + "' is " + std::to_string(value.size()) +
                 " bytes, and its channel list ends " +
                 (at >= value.size() ? "past them" : "before them"));
            return false;
        }
        part.pixelBytes = pixelBytes;
        return true;
    }

    // The chunks of one part's offset table, and the buffers a reader sizes for it.
    std::uint64_t chunkCount(const Part& part) {
        if (!part.dataWindow) {
            return 0; // OpenEXR refuses a header without one, before it allocates
        }
        const auto& box = *part.dataWindow;
        const std::int64_t width = std::int64_t(box[2]) - std::int64_t(box[0]) + 1;
        const std::int64_t height = std::int64_t(box[3]) - std::int64_t(box[1]) + 1;
        if (width < 1 || height < 1) {
            fail("dataWindow (" + std::to_string(box[0]) + ", " + std::to_string(box[1]) +
                 ") to (" + std::to_string(box[2]) + ", " + std::to_string(box[3]) + ") is empty");
            return 0;
        }
        const std::uint64_t w = std::uint64_t(width);
        const std::uint64_t h = std::uint64_t(height);
        std::uint64_t chunks = 0;
        std::uint64_t block = 0;
        if (part.tile) {
            const auto [tileW, tileH] = *part.tile;
            if (tileW < 1 || tileH < 1) {
                fail("the tiles attribute is missing or gives a tile of " + std::to_string(tileW) +
                     "x" + std::to_string(tileH));
                return 0;
            }
            // Level 0 alone: mipmap and ripmap levels only add chunks.
            chunks = times(ceilDiv(w, tileW), ceilDiv(h, tileH));
            block = times(times(tileW, tileH), part.pixelBytes);
        } else {
            chunks = ceilDiv(h, part.lines);
            block = times(times(w, part.lines), part.pixelBytes);
        }
        if (part.chunkCount) {
            if (*part.chunkCount < 0) {
                fail("chunkCount is " + std::to_string(*part.chunkCount));
                return 0;
            }
            chunks = std::max(chunks, std::uint64_t(*part.chunkCount));
        }
        const std::uint64_t image = times(times(w, h), part.pixelBytes);
        m_result.bufferBytes = std::max({m_result.bufferBytes, image, block});
        return chunks;
    }

    const ByteReader& m_bytes;
    std::uint64_t m_at = 0;
    std::size_t m_maxName = 31;
    ExrStructure m_result;
};

} // namespace

ExrStructure exrStructure(const ByteReader& bytes) {
    return HeaderWalk(bytes).run();
}

} // namespace terrain::detail
