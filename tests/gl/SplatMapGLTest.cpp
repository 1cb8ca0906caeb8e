// TerrainDesc::splatMap: a user's weights choose the layered material's layers.
#include "support/GoldenImage.hpp"
#include "support/SceneFrameTest.hpp"

#include <terrain/Error.hpp>
#include <terrain/ErrorCode.hpp>
#include <terrain/Scene.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class SplatMapGLTest : public SceneFrameTest {
protected:
    void SetUp() override {
        SceneFrameTest::SetUp();
        folder = scratchDir("splat");
        fs::create_directories(folder);
    }
    void TearDown() override {
        fs::remove_all(folder);
        SceneFrameTest::TearDown();
    }

    // A uniform splat map of `channels` channels with these weights (0..255).
    fs::path uniformSplat(const std::string& name, int channels, const int (&weights)[4]) const {
        Image image(16, 16, channels, PixelType::U8);
        auto p = image.u8();
        for (std::size_t i = 0; i < p.size(); ++i) {
            p[i] = std::uint8_t(weights[i % std::size_t(channels)]);
        }
        const fs::path path = folder / name;
        image.save(path);
        return path;
    }

    // Mean of channel c over the frame's lower two thirds (the island's slopes in the pose).
    double meanChannel(const Image& image, int c) const {
        return rowsMean(image, height / 3, height, c);
    }

    fs::path folder;
};

// Close over the island's slopes, where the rules give grass, rock and snow.
Camera slopes() {
    return SceneFrameTest::cameraAt({4.0f, 3.2f, 4.0f}, 45.0f, -50.0f);
}

TEST_F(SplatMapGLTest, WeightsChooseTheLayers) {
    SceneDesc desc;
    desc.light.skyLight = false; // the sky's blue in the shade would tint the snow's grey
    desc.terrain.splatMap = uniformSplat("snow.png", 4, {0, 0, 0, 255});
    const Image snow = render(desc, slopes());
    desc.terrain.splatMap = uniformSplat("grass.png", 3, {0, 255, 0, 0});
    const Image grass = render(desc, slopes());
    // All snow: bright and nearly grey; all grass (an RGB map: no snow): green above red and
    // blue, and much darker.
    EXPECT_GT(meanChannel(snow, 0), 150.0);
    EXPECT_LT(std::abs(meanChannel(snow, 0) - meanChannel(snow, 2)), 30.0);
    EXPECT_GT(meanChannel(grass, 1), meanChannel(grass, 0) + 15.0);
    EXPECT_GT(meanChannel(grass, 1), meanChannel(grass, 2) + 15.0);
    EXPECT_GT(meanChannel(snow, 1), meanChannel(grass, 1) + 40.0);
    // Without a splat map the rules' mixture is neither.
    desc.terrain.splatMap.clear();
    EXPECT_GT(compareImages(render(desc, slopes()), grass, 12).outlierFraction, 0.2);
}

TEST_F(SplatMapGLTest, BadSplatMapsNameTheFile) {
    SceneDesc desc;
    desc.terrain.splatMap = folder / "missing.png";
    try {
        Scene scene(*context, desc);
        FAIL() << "a missing splat map must be an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
    }
    desc.terrain.splatMap = uniformSplat("grey.png", 1, {255, 0, 0, 0});
    try {
        Scene scene(*context, desc);
        FAIL() << "a one-channel splat map must be an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_NE(std::string(e.what()).find("terrain.splatMap"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("grey.png"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace terrain::test
