// The bad-input catalogue (docs/bad-input.md), input files: every bad image or config file is a
// terrain::Error naming the file and the problem; odd but valid sizes load.
#include "BadInputSupport.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/TerrainMesh.hpp>

#include <cmath>
#include <limits>

namespace terrain::test {
namespace {

// Pseudo-random pixels: they do not compress, so half a file is missing real pixel data.
Image noise(int w, int h, int channels, PixelType type) {
    Image image(w, h, channels, PixelType::F32);
    std::uint32_t state = 12345;
    for (float& v : image.f32()) {
        state = state * 1664525u + 1013904223u;
        v = float(state >> 8) / float(1u << 24);
    }
    return type == PixelType::F32 ? image : image.converted(type);
}

TEST(BadInput, MissingFile) {
    const ScratchDir dir;
    const fs::path missing = dir / "none.png";
    expectErrorNaming([&] { Image::load(missing); }, {missing.string(), "does not exist"});
    expectErrorNaming([&] { Heightfield::load(missing); }, {missing.string(), "does not exist"});
    const fs::path config = dir / "none.json";
    expectErrorNaming([&] { SceneDesc::load(config); }, {config.string(), "does not exist"});
}

TEST(BadInput, DirectoryInsteadOfFile) {
    const ScratchDir dir;
    const fs::path folder = dir / "folder.png";
    fs::create_directories(folder);
    expectErrorNaming([&] { Image::load(folder); }, {folder.string(), "is a directory"});
    expectErrorNaming([&] { Heightfield::load(folder); }, {folder.string(), "is a directory"});
    expectErrorNaming([&] { SceneDesc::load(folder); }, {folder.string(), "is a directory"});
}

TEST(BadInput, ZeroByteFile) {
    const ScratchDir dir;
    writeBytes(dir / "empty.png", "");
    writeBytes(dir / "empty.json", "");
    expectErrorNaming([&] { Image::load(dir / "empty.png"); }, {"empty.png", "empty (0 bytes)"});
    expectErrorNaming([&] { Heightfield::load(dir / "empty.png"); },
                      {"empty.png", "empty (0 bytes)"});
    expectErrorNaming([&] { SceneDesc::load(dir / "empty.json"); }, {"empty.json", "invalid JSON"});
}

TEST(BadInput, TruncatedPngTiffExr) {
    const ScratchDir dir;
    const std::pair<const char*, PixelType> cases[] = {
        {"cut8.png", PixelType::U8},   {"cut16.png", PixelType::U16}, {"cut8.tif", PixelType::U8},
        {"cut16.tif", PixelType::U16}, {"cutf.tif", PixelType::F32},  {"cut.exr", PixelType::F32}};
    for (const auto& [name, type] : cases) {
        SCOPED_TRACE(name);
        noise(96, 96, 1, type).save(dir / name);
        truncateToHalf(dir / name);
        expectErrorNaming([&] { Image::load(dir / name); }, {name, "truncated or corrupt"});
        expectErrorNaming([&] { Heightfield::load(dir / name); }, {name, "truncated or corrupt"});
    }
}

TEST(BadInput, NonImageFileWithImageExtension) {
    const ScratchDir dir;
    for (const char* name : {"text.png", "text.tif", "text.exr", "text.bmp"}) {
        SCOPED_TRACE(name);
        writeBytes(dir / name, "this is a text file, not an image\n");
        expectErrorNaming([&] { Image::load(dir / name); }, {name, "cannot be read as an image"});
        expectErrorNaming([&] { Heightfield::load(dir / name); },
                          {name, "cannot be read as an image"});
    }
}

TEST(BadInput, OneByOneAndTwoByOneHeightmaps) {
    const ScratchDir dir;
    Image(1, 1, 1, PixelType::U8).save(dir / "1x1.png");
    Image(2, 1, 1, PixelType::U16).save(dir / "2x1.png");
    Image(1, 2, 1, PixelType::F32).save(dir / "1x2.exr");
    expectErrorNaming([&] { Heightfield::load(dir / "1x1.png"); },
                      {"1x1.png", "size 1x1 is too small", "at least 2"});
    expectErrorNaming([&] { Heightfield::load(dir / "2x1.png"); },
                      {"2x1.png", "size 2x1 is too small"});
    expectErrorNaming([&] { Heightfield::load(dir / "1x2.exr"); },
                      {"1x2.exr", "size 1x2 is too small"});
    expectErrorNaming(
        [] {
            Heightfield::fromSamples(2, 1, std::vector<float>{0.0f, 1.0f});
        },
        {"memory", "size 2x1 is too small"});
}

TEST(BadInput, HeaderClaims100000x100000) {
    const ScratchDir dir;
    writeBytes(dir / "huge.png", pngClaiming(100000, 100000));
    // Refused from the header: 10 GB of 8-bit pixels, 40 GB of heights, none of it allocated
    // (the file has no pixel data: a decode would fail with a truncation error instead). Each
    // message names the setting that raises the limit.
    expectErrorNaming(
        [&] { Heightfield::load(dir / "huge.png"); },
        {"huge.png", "100000x100000", "over the limit", "terrain.heightfield.maxBytes"});
    expectErrorNaming(
        [&] { Image::load(dir / "huge.png"); },
        {"huge.png", "100000x100000", "over the limit", "ImageLoadOptions::maxBytes"});
    expectErrorNaming([&] { Image::load(dir / "huge.png", {.limitSetting = "--max-image"}); },
                      {"huge.png", "raise --max-image"});
    // The same header at a size that fits decodes far enough to find the missing pixels.
    writeBytes(dir / "small.png", pngClaiming(64, 64));
    expectErrorNaming([&] { Heightfield::load(dir / "small.png"); }, {"small.png"});
}

TEST(BadInput, InfHeightsInFloatImage) {
    const ScratchDir dir;
    const float bad[] = {std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity()};
    for (const char* ext : {".exr", ".tif"}) {
        for (const float value : bad) {
            Image image(5, 4, 1, PixelType::F32);
            image.f32()[2 * 5 + 3] = value;
            const std::string name = std::string(value > 0 ? "inf" : "minus-inf") + ext;
            SCOPED_TRACE(name);
            image.save(dir / name);
            expectErrorNaming([&] { Heightfield::load(dir / name); },
                              {name, "row 2, column 3", "infinite"});
        }
    }
}

// NaN is a hole, not an error; a field of nothing but NaN has no terrain and is one.
TEST(BadInput, NanHeightsAreHolesUnlessEverySampleIs) {
    const ScratchDir dir;
    for (const char* ext : {".exr", ".tif"}) {
        Image image(5, 4, 1, PixelType::F32);
        image.f32()[2 * 5 + 3] = std::numeric_limits<float>::quiet_NaN();
        const std::string name = std::string("nan") + ext;
        SCOPED_TRACE(name);
        image.save(dir / name);
        const Heightfield field = Heightfield::load(dir / name);
        EXPECT_EQ(field.holeCount(), 1u);
        EXPECT_TRUE(field.isHole(2, 3));
        for (float& v : image.f32()) {
            v = std::numeric_limits<float>::quiet_NaN();
        }
        const std::string all = std::string("all-nan") + ext;
        image.save(dir / all);
        expectErrorNaming([&] { Heightfield::load(dir / all); }, {all, "every one", "nodata"});
    }
}

TEST(BadInput, ScaleThatOverflowsTheHeights) {
    const ScratchDir dir;
    Image image(5, 4, 1, PixelType::F32);
    image.f32()[7] = 1e38f; // finite, but 10 times it is not
    image.save(dir / "big.exr");
    expectErrorNaming([&] { Heightfield::load(dir / "big.exr", {.verticalScale = 10.0f}); },
                      {"big.exr", "verticalScale 10", "beyond the float range"});
    EXPECT_EQ(Heightfield::load(dir / "big.exr").maxHeight(), 1e38f);
}

TEST(BadInput, NonSquareAndOddSizesWork) {
    const ScratchDir dir;
    const std::pair<int, int> sizes[] = {{33, 17}, {2, 3}, {3, 2}, {101, 7}};
    for (const auto& [w, h] : sizes) {
        for (const char* ext : {".png", ".exr"}) {
            const std::string name = std::to_string(w) + "x" + std::to_string(h) + ext;
            SCOPED_TRACE(name);
            noise(w, h, 1, std::string(ext) == ".png" ? PixelType::U16 : PixelType::F32)
                .save(dir / name);
            const Heightfield field = Heightfield::load(dir / name);
            EXPECT_EQ(field.width(), w);
            EXPECT_EQ(field.height(), h);
            const TerrainMesh mesh(field);
            EXPECT_EQ(mesh.vertexCount(), std::size_t(w) * std::size_t(h));
        }
    }
}

} // namespace
} // namespace terrain::test
