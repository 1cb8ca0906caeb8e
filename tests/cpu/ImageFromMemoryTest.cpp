#include <terrain/Error.hpp>
#include <terrain/Image.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

namespace terrain {
namespace {

namespace fs = std::filesystem;

class ImageFromMemoryTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("terrain-image-memory-test-" +
               std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // An image of `type` saved as `name`, and the file's bytes.
    std::vector<std::byte> saved(const std::string& name, PixelType type) {
        Image image(5, 3, 1, type);
        auto bytes = image.bytes();
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            bytes[i] = std::byte(std::uint8_t(i * 37 + 11));
        }
        if (type == PixelType::F32) {
            for (float& v : image.f32()) {
                v = float(&v - image.f32().data()) * 0.25f - 1.0f;
            }
        }
        image.save(dir / name);
        std::ifstream in(dir / name, std::ios::binary);
        std::vector<char> chars((std::istreambuf_iterator<char>(in)), {});
        std::vector<std::byte> out(chars.size());
        std::memcpy(out.data(), chars.data(), chars.size());
        return out;
    }

    fs::path dir;
};

std::string errorOf(std::span<const std::byte> bytes, std::string_view format,
                    const ImageLoadOptions& options = {}) {
    try {
        (void)Image::loadFromMemory(bytes, format, options);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(ImageFromMemoryTest, ReadsWhatLoadReads) {
    const struct {
        const char* name;
        PixelType type;
    } cases[] = {{"a.png", PixelType::U8},
                 {"b.png", PixelType::U16},
                 {"c.tif", PixelType::U16},
                 {"d.tif", PixelType::F32},
                 {"e.exr", PixelType::F32}};
    for (const auto& c : cases) {
        const std::vector<std::byte> bytes = saved(c.name, c.type);
        const Image fromFile = Image::load(dir / c.name);
        const std::string extension = fs::path(c.name).extension().string();
        // An extension with or without its dot, or a whole file name, names the format.
        for (const std::string& format : {extension.substr(1), extension, std::string(c.name)}) {
            const Image fromMemory = Image::loadFromMemory(bytes, format);
            EXPECT_EQ(fromMemory.width(), 5) << c.name << " as " << format;
            EXPECT_EQ(fromMemory.height(), 3);
            EXPECT_EQ(fromMemory.pixelType(), c.type) << c.name;
            ASSERT_EQ(fromMemory.sizeInBytes(), fromFile.sizeInBytes()) << c.name;
            EXPECT_TRUE(std::equal(fromMemory.bytes().begin(), fromMemory.bytes().end(),
                                   fromFile.bytes().begin()))
                << c.name << " as " << format;
        }
    }
}

TEST_F(ImageFromMemoryTest, BadInputThrowsErrorNamingTheFormat) {
    const std::vector<std::byte> png = saved("a.png", PixelType::U16);
    EXPECT_NE(errorOf({}, "png").find("png data in memory': no bytes"), std::string::npos);
    EXPECT_NE(errorOf(png, "").find("no reader for this format"), std::string::npos);
    EXPECT_NE(errorOf(png, "nosuchformat").find("no reader for this format"), std::string::npos);
    // PNG bytes read as TIFF: the TIFF reader refuses them.
    EXPECT_NE(errorOf(png, "tif").find("tif data in memory': cannot be read"), std::string::npos);
    const std::span<const std::byte> truncated(png.data(), png.size() / 2);
    EXPECT_NE(errorOf(truncated, "png").find("png data in memory'"), std::string::npos);
    EXPECT_NE(errorOf(png, "png", ImageLoadOptions{.maxBytes = 8}).find("maxBytes"),
              std::string::npos);
}

TEST_F(ImageFromMemoryTest, NeverReadsAFileOfTheFormatsName) {
    // A file named like the format in the working directory must not be what is read: the
    // bytes in memory are.
    const std::vector<std::byte> png = saved("a.png", PixelType::U8);
    fs::copy_file(dir / "a.png", dir / "png");
    const fs::path before = fs::current_path();
    fs::current_path(dir);
    const std::string error = errorOf(std::span(png.data(), 20), "png");
    fs::current_path(before);
    EXPECT_NE(error.find("cannot be read"), std::string::npos) << error;
}

} // namespace
} // namespace terrain
