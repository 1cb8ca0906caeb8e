// The modern water through the public Scene API: ripples, refraction with absorption, foam and
// the microfacet glint, each against the same frame with its key off.
#include "support/GoldenImage.hpp"
#include "support/SceneFrameTest.hpp"

#include <terrain/Scene.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::test {
namespace {

using WaterLookGLTest = SceneFrameTest;

// Above the shallows south of the island, looking down at the shore.
Camera shorePose() {
    return SceneFrameTest::cameraAt({-3.0f, 2.5f, 4.0f}, 10.0f, -30.0f);
}

// Low over the open sea, looking away from the island and a little down.
Camera seaPose() {
    return SceneFrameTest::cameraAt({-6.0f, 1.0f, -6.0f}, 225.0f, -12.0f);
}

// The refraction looks the scene up where the surface's slope bends the view ray: with ripples
// the seabed moves with the distortion, and a mirror-flat surface (no ripples, no waves) bends
// nothing whatever the distortion.
TEST_F(WaterLookGLTest, RefractionBendsTheSeabedByTheSurfaceSlope) {
    SceneDesc desc;
    desc.water.refractionDistortion = 0.0f;
    const Image straight = render(desc, shorePose());
    desc.water.refractionDistortion = 0.5f; // the default's gentle bend, magnified to be measured
    const Image bent = render(desc, shorePose());
    EXPECT_GT(compareImages(straight, bent, 8).outlierFraction, 0.01);

    desc.water.detailNormals = false;
    const Image flatBent = render(desc, shorePose());
    desc.water.refractionDistortion = 0.0f;
    const Image flatStraight = render(desc, shorePose());
    EXPECT_LT(compareImages(flatStraight, flatBent, 2).outlierFraction, 0.001);
}

// The water's own desc decides whether the scene copies the frame for it: refraction turned on
// through Scene::water().setDesc refracts as a scene built with it does.
TEST_F(WaterLookGLTest, RefractionFollowsTheWatersOwnDesc) {
    SceneDesc desc;
    const Image built = render(desc, shorePose());
    desc.water.refraction = false;
    Scene scene(*context, desc);
    WaterDesc water = scene.water().desc();
    scene.render(shorePose());
    const Image without = context->readPixels();
    water.refraction = true;
    scene.water().setDesc(water);
    scene.render(shorePose());
    const Image turnedOn = context->readPixels();
    EXPECT_GT(compareImages(without, built, 8).outlierFraction, 0.01);
    EXPECT_LT(compareImages(turnedOn, built, 2).outlierFraction, 0.001);
}

// Under water red is absorbed first: against a grey absorption at the green channel's rate, the
// default absorption takes red out of the shallows and leaves blue nearly as it was.
TEST_F(WaterLookGLTest, RefractionAbsorbsRedFirst) {
    SceneDesc desc;
    const Image coloured = render(desc, shorePose());
    desc.water.absorption = glm::vec3(desc.water.absorption.g);
    const Image grey = render(desc, shorePose());
    const int y0 = height / 2;
    const double redLost = rowsMean(grey, y0, height, 0) - rowsMean(coloured, y0, height, 0);
    const double blueLost = rowsMean(grey, y0, height, 2) - rowsMean(coloured, y0, height, 2);
    EXPECT_GT(redLost, 2.0);
    EXPECT_GT(redLost, 3.0 * std::abs(blueLost));
}

// Without the HDR frame there is no scene copy to refract: the water falls back to the depth
// effects' blend, the same frame as with refraction off.
TEST_F(WaterLookGLTest, RefractionNeedsTheHdrFrame) {
    SceneDesc desc;
    desc.post.hdr = false;
    const Image asked = render(desc, shorePose());
    desc.water.refraction = false;
    EXPECT_LT(compareImages(asked, render(desc, shorePose()), 2).outlierFraction, 0.001);
}

// On a calm sea (the default waves are flat) the ripples still move the reflected sky and the
// refracted sea over the whole surface.
TEST_F(WaterLookGLTest, RipplesMoveTheSurfaceOfACalmSea) {
    SceneDesc desc;
    const Image rippled = render(desc, seaPose());
    desc.water.detailNormals = false;
    const Image calm = render(desc, seaPose());
    EXPECT_GT(compareImages(rippled, calm, 6).outlierFraction, 0.1);

    // And they drift: the same pose a few seconds later differs.
    desc.water.detailNormals = true;
    desc.water.speed = 0.0f; // the colour texture's scroll held, so only the ripples move
    EXPECT_GT(compareImages(render(desc, seaPose(), 0.0), render(desc, seaPose(), 3.0), 6)
                  .outlierFraction,
              0.02);
}

// Looking toward the low sun over the sea: the GGX lobe on the ripples makes a column of
// sparkles at full white where the Phong highlight of the same surface is lost in the haze.
TEST_F(WaterLookGLTest, MicrofacetGlintSparklesTowardTheSun) {
    const Camera sunward = cameraAt({0.0f, 1.0f, 0.0f}, 135.0f, 8.0f);
    SceneDesc desc;
    const Image glint = render(desc, sunward, 5.0);
    desc.water.microfacet = false;
    const Image phong = render(desc, sunward, 5.0);
    auto brightest = [&](const Image& image) {
        double most = 0.0;
        for (int y = height / 2; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                most = std::max(most, luma(image, x, y));
            }
        }
        return most;
    };
    EXPECT_GT(brightest(glint), 248.0);
    EXPECT_GT(brightest(glint), brightest(phong) + 8.0);
}

// Near-white pixels: foam (or clouds and snow, which these poses keep the same).
int whitePixels(const SceneFrameTest& t, const Image& image, int width, int height) {
    int count = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            bool white = true;
            for (int c = 0; c < 3; ++c) {
                white = white && t.channel(image, x, y, c) > 185;
            }
            count += white ? 1 : 0;
        }
    }
    return count;
}

// Foam lines the shore where the water is shallow, and gathers on crests where steep waves
// bunch the surface (their Jacobian below foamCrest).
TEST_F(WaterLookGLTest, FoamLinesTheShoreAndTheCrests) {
    SceneDesc desc;
    const int shoreFoam = whitePixels(*this, render(desc, shorePose()), width, height);
    desc.water.foam = false;
    const int shoreBare = whitePixels(*this, render(desc, shorePose()), width, height);
    EXPECT_GT(shoreFoam, shoreBare + width * height / 400);

    // Steep waves crossing: where crests meet their Jacobian falls to about a quarter. The grid
    // is made fine enough (1 unit) to carry 8-unit waves.
    SceneDesc stormy;
    stormy.water.grid = 400;
    stormy.water.waves.waves = {
        {.direction = {1.0f, 0.0f}, .wavelength = 8.0f, .amplitude = 0.6f, .steepness = 1.0f},
        {.direction = {0.0f, 1.0f}, .wavelength = 8.0f, .amplitude = 0.6f, .steepness = 1.0f}};
    const int crestFoam = whitePixels(*this, render(stormy, seaPose(), 1.0), width, height);
    stormy.water.foam = false;
    const int crestBare = whitePixels(*this, render(stormy, seaPose(), 1.0), width, height);
    EXPECT_GT(crestFoam, crestBare + width * height / 400);
}

TEST_F(WaterLookGLTest, ShoreMatchesGolden) {
    EXPECT_TRUE(matchesGolden(render(SceneDesc(), shorePose(), 2.0), "water_shore", tag()));
}

} // namespace
} // namespace terrain::test
