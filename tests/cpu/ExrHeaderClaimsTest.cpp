// OpenEXR headers whose claims a decoder would allocate for: refused with a message before the
// decoder sees them (fuzz_heightfield_image found the first of these: a 100-byte file that made
// OpenEXR allocate 13 GB for its chunk offset table).
#include <terrain/Error.hpp>
#include <terrain/Image.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include <unistd.h>

namespace terrain {
namespace {

using ::testing::HasSubstr;

using Bytes = std::vector<std::byte>;

void append(Bytes& out, const void* data, std::size_t n) {
    const auto* p = static_cast<const std::byte*>(data);
    out.insert(out.end(), p, p + n);
}
void appendText(Bytes& out, const std::string& text) {
    append(out, text.c_str(), text.size() + 1);
}
template <class T>
void appendValue(Bytes& out, T value) { // little-endian on this x86-64 like the file format
    append(out, &value, sizeof value);
}

// An attribute: name, type, int32 size, value.
void attribute(Bytes& out, const std::string& name, const std::string& type, const Bytes& value,
               std::int32_t claimedSize = -1) {
    appendText(out, name);
    appendText(out, type);
    appendValue(out, claimedSize >= 0 ? claimedSize : std::int32_t(value.size()));
    out.insert(out.end(), value.begin(), value.end());
}

Bytes box(std::int32_t xMax, std::int32_t yMax) {
    Bytes b;
    for (const std::int32_t v : {0, 0, xMax, yMax}) {
        appendValue(b, v);
    }
    return b;
}

// A scan-line EXR of one FLOAT channel "Y", uncompressed, as make_corpus.py writes them.
// `extra` adds attributes to the header; `height` can claim more lines than the file holds.
struct ExrOptions {
    int width = 4;
    int height = 4;
    int linesWritten = 4;
    std::uint32_t versionFlags = 0;
    std::int64_t offsetShift = 0; // added to every chunk offset
    Bytes extra;
};

Bytes exr(const ExrOptions& o) {
    Bytes out;
    append(out, "\x76\x2f\x31\x01", 4);
    appendValue(out, std::uint32_t(2) | o.versionFlags);
    Bytes channels;
    appendText(channels, "Y");
    appendValue(channels, std::int32_t(2));  // FLOAT
    appendValue(channels, std::uint32_t(0)); // pLinear and reserved
    appendValue(channels, std::int32_t(1));
    appendValue(channels, std::int32_t(1));
    channels.push_back(std::byte(0));
    attribute(out, "channels", "chlist", channels);
    attribute(out, "compression", "compression", Bytes{std::byte(0)});
    attribute(out, "dataWindow", "box2i", box(o.width - 1, o.height - 1));
    attribute(out, "displayWindow", "box2i", box(o.width - 1, o.height - 1));
    attribute(out, "lineOrder", "lineOrder", Bytes{std::byte(0)});
    Bytes one;
    appendValue(one, 1.0f);
    attribute(out, "pixelAspectRatio", "float", one);
    Bytes centre;
    appendValue(centre, 0.0f);
    appendValue(centre, 0.0f);
    attribute(out, "screenWindowCenter", "v2f", centre);
    attribute(out, "screenWindowWidth", "float", one);
    out.insert(out.end(), o.extra.begin(), o.extra.end());
    out.push_back(std::byte(0));
    const std::size_t lineBytes = std::size_t(o.width) * 4;
    std::uint64_t at = out.size() + 8 * std::size_t(o.linesWritten);
    for (int y = 0; y < o.linesWritten; ++y) {
        appendValue(out, std::uint64_t(std::int64_t(at) + o.offsetShift));
        at += 8 + lineBytes;
    }
    for (int y = 0; y < o.linesWritten; ++y) {
        appendValue(out, std::int32_t(y));
        appendValue(out, std::int32_t(lineBytes));
        for (int x = 0; x < o.width; ++x) {
            appendValue(out, float(y * o.width + x) * 0.5f);
        }
    }
    return out;
}

// The message of the terrain::Error that loading `bytes` from memory throws, and its code.
std::pair<std::string, ErrorCode> refusal(const Bytes& bytes) {
    try {
        Image::loadFromMemory(std::span<const std::byte>(bytes), "exr");
    } catch (const Error& e) {
        return {e.what(), e.code()};
    }
    ADD_FAILURE() << "loaded without an error";
    return {"", ErrorCode::Io};
}

// Loading `bytes` from memory fails with `code` and a message holding `part`.
void expectRefused(const Bytes& bytes, ErrorCode code, const std::string& part) {
    const auto [message, got] = refusal(bytes);
    EXPECT_EQ(got, code);
    EXPECT_THAT(message, HasSubstr(part));
}

TEST(ExrHeaderClaims, AWellFormedFileLoads) {
    const Image image = Image::loadFromMemory(std::span<const std::byte>(exr({})), "exr");
    ASSERT_EQ(image.width(), 4);
    ASSERT_EQ(image.height(), 4);
    EXPECT_FLOAT_EQ(image.f32()[5], 2.5f);
}

TEST(ExrHeaderClaims, AnAttributeLargerThanTheFileIsRefused) {
    ExrOptions o;
    attribute(o.extra, "comments", "opaqueThing", Bytes(16, std::byte('O')), 1212747008);
    expectRefused(exr(o), ErrorCode::BadData,
                  "attribute 'comments' (opaqueThing) claims 1212747008 bytes");
}

TEST(ExrHeaderClaims, ADataWindowWhoseOffsetTableIsNotInTheFileIsRefused) {
    ExrOptions o;
    o.height = 1716518914; // 13.7 GB of chunk offsets, in a file of a few hundred bytes
    expectRefused(exr(o), ErrorCode::BadData, "table of 1716518914 chunk offsets");
}

TEST(ExrHeaderClaims, APreviewLargerThanItsBytesIsRefused) {
    ExrOptions o;
    Bytes preview;
    appendValue(preview, std::uint32_t(65536));
    appendValue(preview, std::uint32_t(65536));
    preview.resize(preview.size() + 16);
    attribute(o.extra, "preview", "preview", preview);
    expectRefused(exr(o), ErrorCode::BadData, "65536x65536 RGBA preview in 16 bytes");
}

TEST(ExrHeaderClaims, AStringPastItsListsEndIsRefused) {
    ExrOptions o;
    Bytes strings;
    appendValue(strings, std::int32_t(3));
    append(strings, "abc", 3);
    appendValue(strings, std::int32_t(2000000000));
    attribute(o.extra, "multiView", "stringvector", strings);
    expectRefused(exr(o), ErrorCode::BadData, "'multiView' claims a string of 2000000000 bytes");
}

TEST(ExrHeaderClaims, ATileOverTheByteLimitIsRefused) {
    ExrOptions o;
    o.versionFlags = 0x200; // tiled
    Bytes tiles;
    appendValue(tiles, std::uint32_t(65536));
    appendValue(tiles, std::uint32_t(65536));
    tiles.push_back(std::byte(0));
    attribute(o.extra, "tiles", "tiledesc", tiles);
    const auto [message, code] = refusal(exr(o));
    EXPECT_EQ(code, ErrorCode::LimitExceeded);
    EXPECT_THAT(message, HasSubstr("need a buffer of 16384 MiB"));
    EXPECT_THAT(message, HasSubstr("ImageLoadOptions::maxBytes"));
}

TEST(ExrHeaderClaims, DeepDataIsRefused) {
    ExrOptions o;
    o.versionFlags = 0x800;
    expectRefused(exr(o), ErrorCode::BadData, "deep data");
}

// Chunk offsets past the end of the bytes: OpenImageIO 2.4's memory reader copied from beyond
// its buffer here (AddressSanitizer in the sanitizer run catches a regression).
TEST(ExrHeaderClaims, ChunkOffsetsPastTheEndReadNothingFromBeyondIt) {
    ExrOptions o;
    o.offsetShift = 1 << 20;
    expectRefused(exr(o), ErrorCode::BadData, "exr data in memory");
}

TEST(ExrHeaderClaims, AFileIsCheckedLikeBytesInMemory) {
    // The process id in the name: two builds' suites may run at once.
    const auto path = std::filesystem::temp_directory_path() /
                      ("terrain-exr-claims-" + std::to_string(::getpid()) + ".exr");
    ExrOptions o;
    o.height = 1716518914;
    const Bytes bytes = exr(o);
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    try {
        Image::load(path);
        ADD_FAILURE() << "loaded without an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_THAT(std::string(e.what()), HasSubstr(path.string()));
        EXPECT_THAT(std::string(e.what()), HasSubstr("chunk offsets"));
    }
    std::filesystem::remove(path);
}

} // namespace
} // namespace terrain
