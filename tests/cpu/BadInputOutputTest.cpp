// The bad-input catalogue (docs/bad-input.md), output paths: an unwritable folder, a directory
// given as the file, and a full disk are terrain::Errors naming the output, and leave the folder
// exactly as it was (an existing file byte-identical, no partial or temporary file).
#include "BadInputSupport.hpp"

#include <terrain/Image.hpp>
#include <terrain/SceneDesc.hpp>

namespace terrain::test {
namespace {

// Incompressible pixels, so the PNG is far larger than the file-size limit below.
Image noisyRgb() {
    Image image(256, 256, 3, PixelType::U8);
    std::uint32_t state = 99;
    for (std::uint8_t& v : image.u8()) {
        state = state * 1664525u + 1013904223u;
        v = std::uint8_t(state >> 24);
    }
    return image;
}

// A config whose JSON is larger than the file-size limit below.
SceneDesc longConfig() {
    SceneDesc desc;
    desc.water.texture = std::string(20000, 'w') + ".png";
    return desc;
}

TEST(BadInput, UnwritableOutputFolder) {
    const ScratchDir dir;
    const fs::path folder = unwritableFolder(dir);
    const fs::path png = folder / "terrain-bad-input.png";
    const fs::path json = folder / "terrain-bad-input.json";
    expectErrorNaming([&] { noisyRgb().save(png); }, {png.string()});
    expectErrorNaming([&] { SceneDesc().save(json); }, {json.string()});
    EXPECT_FALSE(fs::exists(png));
    EXPECT_FALSE(fs::exists(json));
    if (folder != "/proc") {
        EXPECT_TRUE(snapshot(folder).empty());
    }
}

TEST(BadInput, OutputPathIsADirectory) {
    const ScratchDir dir;
    fs::create_directories(dir / "out.png");
    fs::create_directories(dir / "out.json");
    writeBytes(dir / "keep.png", "existing bytes");
    const auto before = snapshot(dir.path());
    expectErrorNaming([&] { noisyRgb().save(dir / "out.png"); }, {"out.png", "is a directory"});
    expectErrorNaming([&] { SceneDesc().save(dir / "out.json"); }, {"out.json", "is a directory"});
    EXPECT_EQ(snapshot(dir.path()), before);
}

TEST(BadInput, OutputFolderDoesNotExist) {
    const ScratchDir dir;
    const fs::path folder = dir / "none";
    expectErrorNaming([&] { noisyRgb().save(folder / "x.png"); },
                      {"'" + folder.string() + "' does not exist"});
    expectErrorNaming([&] { SceneDesc().save(folder / "x.json"); },
                      {"'" + folder.string() + "' does not exist"});
    EXPECT_TRUE(snapshot(dir.path()).empty());
}

TEST(BadInput, FullDisk) {
    const ScratchDir dir;
    const fs::path png = dir / "shot.png";
    const fs::path json = dir / "scene.json";
    // The existing files are small, so rewriting them in place would fit under the limit: only
    // a writer that checks every write notices the disk is full.
    writeBytes(png, "old png bytes");
    writeBytes(json, "{}\n");
    const auto before = snapshot(dir.path());
    const rlim_t limit = 4096;
    const std::string pngError = errorUnderFileSizeLimit(limit, [&] { noisyRgb().save(png); });
    EXPECT_NE(pngError.find(png.string()), std::string::npos) << pngError;
    EXPECT_NE(pngError.find("writing failed"), std::string::npos) << pngError;
    const std::string jsonError = errorUnderFileSizeLimit(limit, [&] { longConfig().save(json); });
    EXPECT_NE(jsonError.find(json.string()), std::string::npos) << jsonError;
    EXPECT_NE(jsonError.find("writing failed"), std::string::npos) << jsonError;
    EXPECT_EQ(snapshot(dir.path()), before);
    // Without the limit the same writes succeed: the limit, not the data, made them fail.
    noisyRgb().save(png);
    longConfig().save(json);
    EXPECT_GT(fs::file_size(png), limit);
    EXPECT_GT(fs::file_size(json), limit);
}

} // namespace
} // namespace terrain::test
