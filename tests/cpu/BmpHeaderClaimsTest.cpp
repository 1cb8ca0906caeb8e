// BMP headers whose claims OpenImageIO's reader allocates for inside open(): refused with a
// message before the reader sees them (fuzz_heightfield_image found the first: a 70-byte
// run-length-encoded BMP claiming 16711684 x 238 pixels made it throw std::length_error).
#include <terrain/Error.hpp>
#include <terrain/Image.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace terrain {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

const fs::path kCorpus =
    fs::path(TERRAIN_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "fuzz_heightfield_image";

std::vector<std::byte> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> chars{std::istreambuf_iterator<char>(in), {}};
    std::vector<std::byte> bytes(chars.size());
    std::memcpy(bytes.data(), chars.data(), chars.size());
    return bytes;
}

template <class T>
void put(std::vector<std::byte>& bytes, std::size_t at, T value) { // little-endian, as BMP
    std::memcpy(bytes.data() + at, &value, sizeof value);
}

// What loading `bytes` throws (code and message); fails the test when it loads.
Error loadError(std::span<const std::byte> bytes, const ImageLoadOptions& options = {}) {
    try {
        (void)Image::loadFromMemory(bytes, "bmp", options);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "the BMP loaded";
    return Error(ErrorCode::Unspecified, "");
}

TEST(BmpHeaderClaims, AWellFormedFileLoads) {
    const Image image = Image::loadFromMemory(readBytes(kCorpus / "bmp-u8-palette-4x4.bmp"), "bmp");
    EXPECT_EQ(image.width(), 4);
    EXPECT_EQ(image.height(), 4);
    // Rows stored top-down (a negative height) are a size too.
    EXPECT_EQ(Image::loadFromMemory(readBytes(kCorpus / "bmp-u8-palette-5x3-top-down.bmp"), "bmp")
                  .height(),
              3);
}

TEST(BmpHeaderClaims, TheFuzzersRunLengthFileIsRefusedBeforeTheReaderAllocates) {
    const fs::path file = kCorpus / "crash-bmp-rle-claims-16711684x238.bmp";
    const Error e = loadError(readBytes(file));
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
    EXPECT_THAT(e.what(), HasSubstr("its BMP header claims 15172 MiB of pixels"));
    EXPECT_THAT(e.what(), HasSubstr("ImageLoadOptions::maxBytes"));
    // From a file the same walk runs, and the message names the path.
    try {
        (void)Image::load(file);
        ADD_FAILURE() << "the BMP loaded";
    } catch (const Error& fromFile) {
        EXPECT_EQ(fromFile.code(), ErrorCode::LimitExceeded);
        EXPECT_THAT(fromFile.what(), HasSubstr(file.string()));
    }
}

TEST(BmpHeaderClaims, AnythingTheReaderThrowsBecomesAnErrorNamingTheImage) {
    // With no limit, the walk lets the claim through and OpenImageIO's reader throws
    // (std::length_error): it must come back as an Error, never as another exception type.
    ImageLoadOptions unlimited;
    unlimited.maxBytes = std::numeric_limits<std::size_t>::max();
    const Error e =
        loadError(readBytes(kCorpus / "crash-bmp-rle-claims-16711684x238.bmp"), unlimited);
    EXPECT_EQ(e.code(), ErrorCode::BadData);
    EXPECT_THAT(e.what(), HasSubstr("bmp data in memory"));
    EXPECT_THAT(e.what(), HasSubstr("its reader failed"));
}

TEST(BmpHeaderClaims, ASizeOverTheCallersLimitIsRefused) {
    std::vector<std::byte> bytes = readBytes(kCorpus / "bmp-u8-palette-4x4.bmp");
    put<std::int32_t>(bytes, 18, 1000); // width
    put<std::int32_t>(bytes, 22, 600);  // height: 2.3 MiB at 4 bytes a pixel
    ImageLoadOptions small;
    small.maxBytes = std::size_t(1) << 20;
    small.limitSetting = "terrain.heightfield.maxBytes";
    const Error e = loadError(bytes, small);
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
    EXPECT_THAT(e.what(),
                HasSubstr("over the limit of 1 MiB (raise terrain.heightfield.maxBytes)"));
}

TEST(BmpHeaderClaims, BrokenHeadersAreNamed) {
    const std::vector<std::byte> good = readBytes(kCorpus / "bmp-u8-palette-4x4.bmp");
    {
        const std::vector<std::byte> cut(good.begin(), good.begin() + 16);
        const Error e = loadError(cut);
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_THAT(e.what(), HasSubstr("its BMP file header ends before the DIB header's size"));
    }
    {
        const std::vector<std::byte> cut(good.begin(), good.begin() + 22);
        EXPECT_THAT(loadError(cut).what(), HasSubstr("ends before the image size"));
    }
    {
        std::vector<std::byte> bytes = good;
        put<std::uint32_t>(bytes, 14, 20);
        EXPECT_THAT(loadError(bytes).what(), HasSubstr("DIB header claims 20 bytes"));
    }
    {
        std::vector<std::byte> bytes = good;
        put<std::int32_t>(bytes, 18, -4);
        const Error e = loadError(bytes);
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_THAT(e.what(), HasSubstr("gives a size of -4x4"));
    }
}

// fuzz_heightfield_image crash-bmp-rle8-of-24-bit-pixels.bmp: a 131-byte BMP of 16131 x 2
// 24-bit pixels "compressed" with RLE8; OpenImageIO's reader decoded 8-bit runs and read them
// as 24-bit pixels far past its buffer (ASan: SEGV). Formats it would misread are refused.
TEST(BmpHeaderClaims, APixelFormatTheReaderWouldMisreadIsRefused) {
    const Error e = loadError(readBytes(kCorpus / "crash-bmp-rle8-of-24-bit-pixels.bmp"));
    EXPECT_EQ(e.code(), ErrorCode::BadData);
    EXPECT_THAT(e.what(), HasSubstr("run-length encoding RLE8 for 24-bit pixels"));
    std::vector<std::byte> bytes = readBytes(kCorpus / "bmp-u8-palette-4x4.bmp");
    put<std::uint16_t>(bytes, 28, 7); // bits a pixel
    EXPECT_THAT(loadError(bytes).what(), HasSubstr("gives 7 bits a pixel"));
    bytes = readBytes(kCorpus / "bmp-u8-palette-4x4.bmp");
    put<std::uint32_t>(bytes, 46, 4000); // colours used
    EXPECT_THAT(loadError(bytes).what(), HasSubstr("a palette of 4000 colours"));
}

} // namespace
} // namespace terrain
