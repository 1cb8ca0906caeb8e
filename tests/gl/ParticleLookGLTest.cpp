// Rain streaks and soft particles through the public Scene API.
#include "support/GoldenImage.hpp"
#include "support/SceneFrameTest.hpp"

#include "core/ProceduralTextures.hpp"

#include <terrain/Scene.hpp>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <vector>

namespace terrain::test {
namespace {

using ParticleLookGLTest = SceneFrameTest;

const glm::vec3 kRainEye{-6.0f, 0.5f, -6.0f};

// Rain without fog puffs around kRainEye (the scene's starting camera: the rain is spawned
// around it): drops from the first frame (prewarmed), no puff ever spawns.
SceneDesc rainOnly(int drops) {
    SceneDesc desc;
    desc.camera.position = kRainEye;
    desc.weather.enabled = true;
    desc.weather.rain.count = drops;
    desc.weather.fog.spawnRate = 0.0f;
    return desc;
}

// Low over the sea, looking up into the rain, downwind (it drifts toward +x as it falls).
Camera rainPose() {
    return SceneFrameTest::cameraAt(kRainEye, 20.0f, 25.0f);
}

// The rain's marks, as runs of changed pixels along rows (across) or columns (along the fall).
std::vector<int> rainRuns(const SceneFrameTest& t, const Image& rain, const Image& dry, int width,
                          int height, bool alongColumns) {
    std::vector<int> runs;
    const int lines = alongColumns ? width : height;
    const int length = alongColumns ? height : width;
    for (int line = 0; line < lines; ++line) {
        int run = 0;
        for (int i = 0; i <= length; ++i) {
            const int x = alongColumns ? line : i;
            const int y = alongColumns ? i : line;
            if (i < length && std::abs(t.luma(rain, x, y) - t.luma(dry, x, y)) > 8.0) {
                ++run;
            } else if (run > 0) {
                runs.push_back(run);
                run = 0;
            }
        }
    }
    std::sort(runs.begin(), runs.end());
    return runs;
}

// Streaks are thin: at most weather.rainStreakWidth pixels across (plus rasterisation) and
// rainStreakLength long (up to half again where two streaks happen to meet end to end).
TEST_F(ParticleLookGLTest, RainStreaksStayThin) {
    SceneDesc desc = rainOnly(300);
    desc.weather.rainStreakLength = 24.0f;
    const Image dry = render(rainOnly(1), rainPose());
    const Image wet = render(desc, rainPose());
    const std::vector<int> along = rainRuns(*this, wet, dry, width, height, true);
    const std::vector<int> across = rainRuns(*this, wet, dry, width, height, false);
    ASSERT_FALSE(along.empty()) << "the rain must show";
    EXPECT_LE(along.back(), 36);
    // A percentile across, so streaks that happen to touch are not one wide one.
    EXPECT_LE(across[across.size() * 95 / 100], 4);
    EXPECT_LE(across[across.size() / 2], 2);
}

// Drops falling right past the eye: the reference's billboards become bars hundreds of pixels
// long over the view; streaks fade out nearer than weather.rainNearFade instead.
TEST_F(ParticleLookGLTest, RainPastTheEyeFadesInsteadOfCoveringTheView) {
    SceneDesc desc = rainOnly(300);
    desc.weather.rain.direction = {0.0f, -1.0f, 0.0f};
    desc.weather.rain.radius = 0.6f;
    SceneDesc dry = desc;
    dry.weather.rain.count = 1;
    const double streaks =
        compareImages(render(desc, rainPose()), render(dry, rainPose()), 8).outlierFraction;
    desc.weather.rainStreaks = false;
    dry.weather.rainStreaks = false;
    const double bars =
        compareImages(render(desc, rainPose()), render(dry, rainPose()), 8).outlierFraction;
    EXPECT_LT(streaks, 0.02);
    EXPECT_GT(bars, 0.1) << "the reference's billboards, for contrast";
}

// Fog puffs without rain, four times as opaque as the default so they show plainly, there from
// the first frame (prewarmed).
SceneDesc puffsOnly() {
    SceneDesc desc;
    desc.weather.enabled = true;
    desc.weather.rain.count = 1;
    desc.weather.fog.prewarm = true;
    desc.weather.fog.colour.a = 0.3f;
    return desc;
}

SceneDesc withoutPuffs(SceneDesc desc) {
    desc.weather.fog.spawnRate = 0.0f;
    desc.weather.fog.prewarm = false;
    return desc;
}

// Just over the sea, looking at the island through the puffs.
Camera puffPose() {
    return SceneFrameTest::cameraAt({-6.0f, 0.2f, -6.0f}, 45.0f, -2.0f);
}

// Fog puffs sit on the water; soft particles fade each fragment by its distance in front of the
// scene behind it. A fade distance far longer than the scene hides every puff (the frame without
// puffs); a vanishing one is the hard-edged frame (soft particles off), up to the puffs' edges.
TEST_F(ParticleLookGLTest, SoftParticlesFadeByTheDepthBehindThem) {
    const Camera camera = puffPose();
    SceneDesc desc = puffsOnly();
    const Image without = render(withoutPuffs(desc), camera);

    desc.weather.softParticles = false;
    const Image hard = render(desc, camera);
    ASSERT_GT(compareImages(hard, without, 6).outlierFraction, 0.05) << "the puffs must show";

    // The puffs' own pixels, for the hard-edge comparison (the low-resolution layer blurs edges
    // by a few pixels; the next test compares it with these).
    desc.weather.fogDownsample = 1;
    desc.weather.softParticles = true;
    desc.weather.fogSoftDistance = 1e6f;
    EXPECT_LT(compareImages(render(desc, camera), without, 3).outlierFraction, 0.002);
    desc.weather.fogSoftDistance = 1e-4f;
    EXPECT_LT(compareImages(render(desc, camera), hard, 6).outlierFraction, 0.01);
    desc.weather.fogSoftDistance = SceneDesc().weather.fogSoftDistance;
    const Image soft = render(desc, camera);
    EXPECT_GT(compareImages(soft, hard, 3).outlierFraction, 0.01) << "the default fade shows";
}

// Soft puffs drawn into a layer a quarter of the frame's size on each side (the default) and
// blended over it look like the puffs drawn into the frame: same fog, a few pixels softer at the
// edges of what stands in front of them. Each layer pixel tests the depth at its centre, so
// along the island's outline a band of about one layer pixel takes the fog of its neighbour:
// here 1.1% of the pixels (0.9% with FXAA off), all on the outline.
TEST_F(ParticleLookGLTest, FogPuffsInALowResolutionLayerLookLikeThePuffsAtFullResolution) {
    const Camera camera = puffPose();
    SceneDesc desc = puffsOnly();
    const Image without = render(withoutPuffs(desc), camera);
    ASSERT_EQ(desc.weather.fogDownsample, 4);
    const Image layered = render(desc, camera);
    desc.weather.fogDownsample = 1;
    const Image full = render(desc, camera);
    ASSERT_GT(compareImages(full, without, 6).outlierFraction, 0.05) << "the puffs must show";
    ASSERT_GT(compareImages(layered, without, 6).outlierFraction, 0.05) << "in the layer too";
    const ImageDifference d = compareImages(layered, full, 6);
    EXPECT_LT(d.outlierFraction, 0.02);
    EXPECT_LT(d.meanDifference, 0.5);
    EXPECT_GT(d.maxDifference, 0) << "not the same pixels: the layer was used";
}

// The weather's shaders and sprites are made the first time it draws when a scene starts with it
// off (most do): turned on later, it draws what a scene that started with it on draws.
TEST_F(ParticleLookGLTest, WeatherTurnedOnLaterDrawsWhatItDrawsFromTheStart) {
    SceneDesc on;
    on.weather.enabled = true;
    on.weather.fog.prewarm = true;
    on.weather.rain.prewarm = true;
    const Image fromTheStart = render(on, rainPose());
    SceneDesc off = on;
    off.weather.enabled = false;
    Scene scene(*context, off);
    scene.render(rainPose());
    const Image dry = context->readPixels();
    scene.weather().setEnabled(true);
    scene.render(rainPose());
    const Image later = context->readPixels();
    ASSERT_GT(compareImages(fromTheStart, dry, 8).outlierFraction, 0.02) << "the rain must show";
    EXPECT_EQ(compareImages(later, fromTheStart, 1).maxDifference, 0);
}

// How much the rain lightens a frame: the sum over pixels of what it adds to each channel.
double rainLight(const SceneFrameTest& t, const Image& rain, const Image& dry) {
    double sum = 0.0;
    for (int y = 0; y < rain.height(); ++y) {
        for (int x = 0; x < rain.width(); ++x) {
            for (int c = 0; c < 3; ++c) {
                sum += std::max(0, t.channel(rain, x, y, c) - t.channel(dry, x, y, c));
            }
        }
    }
    return sum;
}

// The procedural drop is worked out in the fragment shader (particle.frag's rainProfile), not
// read from its sprite: the same sprite given as a file draws about as much rain, in the same
// places, streaks and the reference's billboards alike.
TEST_F(ParticleLookGLTest, TheProceduralDropsFormulaDrawsWhatItsSpriteDraws) {
    const std::filesystem::path dir = scratchDir("rain-sprite");
    std::filesystem::create_directories(dir);
    const std::filesystem::path sprite = dir / "rain.png";
    detail::rainSprite(64).save(sprite);
    for (const bool streaks : {true, false}) {
        SCOPED_TRACE(streaks ? "streaks" : "billboards");
        SceneDesc formula = rainOnly(2000);
        formula.weather.rainStreaks = streaks;
        SceneDesc textured = formula;
        // Decoded as sRGB like any image file: white stays white, and alpha is linear anyway.
        textured.weather.rainTexture = sprite;
        const Image dry = render(rainOnly(1), rainPose());
        const Image a = render(formula, rainPose());
        const Image b = render(textured, rainPose());
        const double light = rainLight(*this, b, dry);
        ASSERT_GT(light, 1000.0) << "the rain must show";
        EXPECT_NEAR(rainLight(*this, a, dry) / light, 1.0, 0.15);
        // The same drops: where one draws rain the other does too.
        EXPECT_LT(compareImages(a, b, 24).outlierFraction, 0.01);
    }
    std::filesystem::remove_all(dir);
}

TEST_F(ParticleLookGLTest, RainAndFogMatchGolden) {
    SceneDesc desc;
    desc.weather.enabled = true;
    desc.weather.fog.prewarm = true;
    EXPECT_TRUE(matchesGolden(render(desc, rainPose()), "weather_streaks_soft", tag()));
}

} // namespace
} // namespace terrain::test
