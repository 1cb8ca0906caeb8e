#include <terrain/Error.hpp>
#include <terrain/Image.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace terrain {
namespace {

namespace fs = std::filesystem;

class ImageTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("terrain-image-test-" +
               std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

Image gradient(int w, int h, int channels, PixelType type) {
    Image image(w, h, channels, PixelType::F32);
    auto p = image.f32();
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < channels; ++c) {
                p[(std::size_t(y) * w + x) * channels + c] =
                    float(x + y * w + c * 7) / float(w * h + 30);
            }
        }
    }
    return type == PixelType::F32 ? image : image.converted(type);
}

void expectEqualPixels(const Image& a, const Image& b) {
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    ASSERT_EQ(a.channels(), b.channels());
    ASSERT_EQ(a.pixelType(), b.pixelType());
    ASSERT_EQ(a.sizeInBytes(), b.sizeInBytes());
    EXPECT_TRUE(std::equal(a.bytes().begin(), a.bytes().end(), b.bytes().begin()));
}

TEST_F(ImageTest, PngRoundTripKeeps8BitPixels) {
    for (int channels = 1; channels <= 4; ++channels) {
        const Image image = gradient(13, 7, channels, PixelType::U8);
        const fs::path path = dir / ("u8-" + std::to_string(channels) + ".png");
        image.save(path);
        expectEqualPixels(Image::load(path), image);
    }
}

TEST_F(ImageTest, PngRoundTripKeeps16BitPixels) {
    const Image image = gradient(17, 9, 1, PixelType::U16);
    const fs::path path = dir / "u16.png";
    image.save(path);
    const Image loaded = Image::load(path);
    EXPECT_EQ(loaded.pixelType(), PixelType::U16);
    expectEqualPixels(loaded, image);
}

TEST_F(ImageTest, ExrAndTiffRoundTripKeepFloatPixels) {
    const Image image = gradient(11, 5, 3, PixelType::F32);
    for (const char* name : {"f32.exr", "f32.tif"}) {
        const fs::path path = dir / name;
        image.save(path);
        const Image loaded = Image::load(path);
        EXPECT_EQ(loaded.pixelType(), PixelType::F32) << name;
        expectEqualPixels(loaded, image);
    }
}

TEST_F(ImageTest, TiffKeeps16Bit) {
    const Image image = gradient(8, 8, 1, PixelType::U16);
    image.save(dir / "u16.tif");
    expectEqualPixels(Image::load(dir / "u16.tif"), image);
}

TEST_F(ImageTest, FlipAndConvert) {
    Image image(2, 2, 1, PixelType::U8);
    image.u8()[0] = 10;
    image.u8()[2] = 20;
    const Image flipped = image.flippedVertically();
    EXPECT_EQ(flipped.u8()[0], 20);
    EXPECT_EQ(flipped.u8()[2], 10);
    const Image asFloat = image.converted(PixelType::F32);
    EXPECT_FLOAT_EQ(asFloat.f32()[2], 20.0f / 255.0f);
    EXPECT_EQ(asFloat.converted(PixelType::U8).u8()[2], 20);
    EXPECT_THROW(image.u16(), Error);
}

TEST_F(ImageTest, MissingFileNamesThePath) {
    try {
        Image::load(dir / "nope.png");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("nope.png"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
}

TEST_F(ImageTest, DirectoryEmptyAndNonImageFilesAreErrors) {
    EXPECT_THROW(Image::load(dir), Error);
    std::ofstream(dir / "empty.png").close();
    EXPECT_THROW(Image::load(dir / "empty.png"), Error);
    std::ofstream(dir / "text.png") << "this is not a PNG file at all, just text\n";
    try {
        Image::load(dir / "text.png");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("text.png"), std::string::npos) << e.what();
    }
}

TEST_F(ImageTest, TruncatedPngIsAnError) {
    gradient(64, 64, 3, PixelType::U8).save(dir / "full.png");
    std::ifstream in(dir / "full.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut.png", std::ios::binary)
        .write(bytes.data(), std::streamsize(bytes.size() / 2));
    try {
        Image::load(dir / "cut.png");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cut.png"), std::string::npos) << e.what();
    }
}

TEST_F(ImageTest, OversizedImageIsRefusedBeforeReading) {
    gradient(64, 64, 1, PixelType::U8).save(dir / "big.png");
    try {
        Image::load(dir / "big.png", {.maxBytes = 1000});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("maxBytes"), std::string::npos) << e.what();
    }
}

TEST_F(ImageTest, SaveIsAtomic) {
    const Image image = gradient(4, 4, 3, PixelType::U8);
    image.save(dir / "keep.png");
    const auto before = fs::file_size(dir / "keep.png");
    EXPECT_THROW(Image().save(dir / "keep.png"), Error);
    EXPECT_THROW(image.save(dir / "missing-folder" / "x.png"), Error);
    EXPECT_THROW(image.save(dir), Error); // a directory
    EXPECT_EQ(fs::file_size(dir / "keep.png"), before);
    int files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) {
        ++files;
    }
    EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST_F(ImageTest, InvalidConstructionIsAnError) {
    EXPECT_THROW(Image(-1, 2, 1, PixelType::U8), Error);
    EXPECT_THROW(Image(2, 2, 5, PixelType::U8), Error);
}

} // namespace
} // namespace terrain

namespace terrain {
namespace {

TEST(ImageEncodeTest, PngInMemoryRoundTripsThroughLoadFromMemory) {
    Image image(5, 3, 2, PixelType::U16);
    auto px = image.u16();
    for (std::size_t i = 0; i < px.size(); ++i) {
        px[i] = std::uint16_t(i * 4099);
    }
    const std::vector<std::byte> png = image.encode("png");
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png[1], std::byte{'P'});
    const Image back = Image::loadFromMemory(png, "png");
    ASSERT_EQ(back.pixelType(), PixelType::U16);
    EXPECT_TRUE(std::equal(back.u16().begin(), back.u16().end(), px.begin(), px.end()));
    EXPECT_THROW(image.encode("no-such-format"), Error);
    EXPECT_THROW(Image().encode("png"), Error);
}

} // namespace
} // namespace terrain
