// The modern look (HDR, tone mapping, FXAA, the Preetham sky with clouds, aerial perspective,
// the default sun) through the public Scene API, beside the reference look it replaced.
#include "support/GoldenImage.hpp"
#include "support/SceneFrameTest.hpp"

#include <terrain/Scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace terrain::test {
namespace {

using LookGLTest = SceneFrameTest;

// The reference look is the picture from before the modern look, pixel for pixel within the
// golden tolerance: its golden is the default island's golden from before.
TEST_F(LookGLTest, ReferenceLookMatchesThePictureFromBefore) {
    const SceneDesc desc = SceneDesc().withReferenceLook();
    EXPECT_TRUE(
        matchesGolden(render(desc, Camera(desc.cameraDesc())), "scene_reference_look", tag()));
}

// The HDR target and the post pass change nothing by themselves: without tone mapping, FXAA or
// exposure the frame is the direct one (16-bit floats hold every 8-bit sRGB level). The water is
// made opaque here: translucent water blends in linear light in the HDR target, while the
// direct path's blending into sRGB storage is the driver's choice (llvmpipe's differs visibly
// in the shallows).
TEST_F(LookGLTest, HdrWithoutToneMappingIsTheDirectFrame) {
    SceneDesc desc = SceneDesc().withReferenceLook();
    desc.water.depthEffects = false;
    const Camera camera(desc.cameraDesc());
    const Image direct = render(desc, camera);
    desc.post.hdr = true;
    const Image viaHdr = render(desc, camera);
    const ImageDifference d = compareImages(direct, viaHdr, 2);
    EXPECT_LT(d.meanDifference, 0.1);
    EXPECT_LT(d.outlierFraction, 0.001);
}

TEST_F(LookGLTest, ExposureAndToneMappingChangeTheFrame) {
    SceneDesc desc;
    desc.post.fxaa = false;
    const Camera camera(desc.cameraDesc());
    const Image base = render(desc, camera);
    desc.post.exposure = 2.0f;
    const Image brighter = render(desc, camera);
    EXPECT_GT(rowsMean(brighter, 0, height, 1), rowsMean(base, 0, height, 1) + 20.0);
    desc.post.exposure = 1.0f;
    desc.post.toneMapping = ToneMapping::None;
    EXPECT_GT(compareImages(base, render(desc, camera), 8).outlierFraction, 0.2)
        << "ACES must differ from a clamp";
}

// FXAA changes pixels on edges (a high local contrast in the unfiltered frame) and nowhere else.
TEST_F(LookGLTest, FxaaSmoothsEdgesOnly) {
    SceneDesc desc;
    desc.post.fxaa = false;
    const Camera camera(desc.cameraDesc());
    const Image plain = render(desc, camera);
    desc.post.fxaa = true;
    const Image smoothed = render(desc, camera);
    int changed = 0;
    int changedOffEdges = 0;
    for (int y = 1; y + 1 < height; ++y) {
        for (int x = 1; x + 1 < width; ++x) {
            int most = 0;
            for (int c = 0; c < 3; ++c) {
                most =
                    std::max(most, std::abs(channel(plain, x, y, c) - channel(smoothed, x, y, c)));
            }
            if (most <= 2) {
                continue;
            }
            ++changed;
            double lo = 255.0;
            double hi = 0.0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    lo = std::min(lo, luma(plain, x + dx, y + dy));
                    hi = std::max(hi, luma(plain, x + dx, y + dy));
                }
            }
            changedOffEdges += hi - lo < 6.0 ? 1 : 0;
        }
    }
    EXPECT_GT(changed, width * height / 200) << "FXAA must smooth the island's outline";
    EXPECT_LT(changedOffEdges, changed / 20) << "FXAA must leave flat areas alone";
}

// The default sun stands so that shadows show from the start pose: a fair share of the frame
// is darker with them than without.
TEST_F(LookGLTest, ShadowsShowFromTheStartPose) {
    SceneDesc desc;
    const Camera camera(desc.cameraDesc());
    const Image shadowed = render(desc, camera);
    desc.shadow.enabled = false;
    const Image unshadowed = render(desc, camera);
    int darker = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            darker += luma(unshadowed, x, y) - luma(shadowed, x, y) > 6.0 ? 1 : 0;
        }
    }
    EXPECT_GT(darker, width * height / 50) << "shadows must be visible at the start pose";

    // The reference's sun behind the camera showed almost none: the test can tell.
    SceneDesc reference = SceneDesc().withReferenceLook();
    const Image before = render(reference, camera);
    reference.shadow.enabled = false;
    const Image beforeUnshadowed = render(reference, camera);
    int darkerBefore = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            darkerBefore += luma(beforeUnshadowed, x, y) - luma(before, x, y) > 6.0 ? 1 : 0;
        }
    }
    EXPECT_LT(darkerBefore, darker / 3);
}

// The sky's light: ground in shade turns bluer and brighter (the sky's colour, stronger than the
// flat ambient under the low default sun); with a sky that has no light of its own, nothing
// changes.
TEST_F(LookGLTest, SkyLightTintsAndLiftsTheShade) {
    SceneDesc desc;
    const Camera camera(desc.cameraDesc());
    const Image sky = render(desc, camera);
    desc.light.skyLight = false;
    const Image flat = render(desc, camera);
    // Over the island (the middle of the frame): bluer against red, and brighter.
    auto over = [&](const Image& image, int c) {
        double sum = 0.0;
        int n = 0;
        for (int y = height * 2 / 5; y < height * 3 / 4; ++y) {
            for (int x = width / 4; x < width * 3 / 4; ++x) {
                sum += channel(image, x, y, c);
                ++n;
            }
        }
        return sum / n;
    };
    EXPECT_GT(over(sky, 2) - over(sky, 0), over(flat, 2) - over(flat, 0) + 3.0);
    EXPECT_GT(over(sky, 1), over(flat, 1) + 3.0);
    desc.skybox.model = SkyModel::Gradient;
    const Image gradientFlat = render(desc, camera);
    desc.light.skyLight = true;
    EXPECT_EQ(compareImages(render(desc, camera), gradientFlat, 1).maxDifference, 0);
}

// The clouds drift with time; without them the sky does not change.
TEST_F(LookGLTest, CloudsDriftWithTime) {
    SceneDesc desc;
    const Camera upward = cameraAt({0.0f, 2.0f, 0.0f}, 30.0f, 35.0f);
    const Image now = render(desc, upward, 0.0);
    const Image later = render(desc, upward, 60.0);
    EXPECT_GT(compareImages(now, later, 6).outlierFraction, 0.05);
    desc.skybox.clouds = false;
    EXPECT_LT(
        compareImages(render(desc, upward, 0.0), render(desc, upward, 60.0), 2).outlierFraction,
        0.001);
}

// Aerial perspective: far water fades into the sky's own colour at the horizon, so the frame has
// no step there (the largest change between neighbouring rows around the horizon is small); the
// reference look drew a bright line between its fogged water and its sky.
TEST_F(LookGLTest, AerialPerspectiveClosesTheHorizonSeam) {
    // Low over the open sea, looking away from the island, level: the horizon is mid-frame.
    const Camera level = cameraAt({-6.0f, -0.5f, -6.0f}, 225.0f, 0.0f);
    auto largestStep = [&](const Image& image) {
        double worst = 0.0;
        for (int y = height / 2 - 10; y < height / 2 + 10; ++y) {
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(rowsMean(image, y, y + 1, c) -
                                                 rowsMean(image, y + 1, y + 2, c)));
            }
        }
        return worst;
    };
    SceneDesc desc;
    desc.post.fxaa = false;
    const double modern = largestStep(render(desc, level));
    const double reference = largestStep(render(SceneDesc().withReferenceLook(), level));
    EXPECT_LT(modern, 4.0);
    EXPECT_GT(reference, 2.0 * modern);
}

// Normals per fragment at sample resolution: a coarse LOD shades like the finest one, where
// per-vertex normals smear the slopes across its large triangles.
TEST_F(LookGLTest, FragmentNormalsShadeCoarseLodLikeTheFinest) {
    SceneDesc desc;
    desc.post.fxaa = false;
    desc.skybox.aerialPerspective = false;
    const Camera camera(desc.cameraDesc());
    desc.terrain.lod.vertexSpacingPixels = 1.0f; // every sample: the reference frame
    const Image finest = render(desc, camera);
    desc.terrain.lod.vertexSpacingPixels = 40.0f; // triangles 40 pixels across
    const Image coarsePerFragment = render(desc, camera);
    desc.terrain.fragmentNormals = false;
    const Image coarsePerVertex = render(desc, camera);
    const double perFragment = compareImages(finest, coarsePerFragment, 12).outlierFraction;
    const double perVertex = compareImages(finest, coarsePerVertex, 12).outlierFraction;
    EXPECT_GT(perVertex, 0.02) << "the coarse level must be coarse enough to show";
    EXPECT_LT(perFragment, perVertex / 2.0);
}

// The fragment normals' texture of height differences gives the normals four height taps give:
// close over the island's slopes at a coarse LOD, where the fragment normals are all the detail
// there is, the two frames match to a level or two (16-bit rounding), and a frame whose normals
// were wrong (those of the per-vertex path) would not.
TEST_F(LookGLTest, FragmentNormalsFromTheDifferenceTextureMatchTheFourTaps) {
    SceneDesc desc;
    desc.post.fxaa = false;
    desc.terrain.lod.vertexSpacingPixels = 40.0f;
    const Camera camera = cameraAt({4.0f, 3.2f, 4.0f}, 45.0f, -50.0f);
    const Image oneTap = render(desc, camera);
    desc.terrain.fragmentNormalTexture = false;
    const Image fourTaps = render(desc, camera);
    desc.terrain.fragmentNormals = false;
    const Image perVertex = render(desc, camera);
    const ImageDifference same = compareImages(oneTap, fourTaps, 2);
    EXPECT_LT(same.outlierFraction, 0.001)
        << writeTestOutput(same.diff, "normal_texture." + tag() + ".diff.png");
    EXPECT_LE(same.maxDifference, 4);
    EXPECT_GT(compareImages(oneTap, perVertex, 2).outlierFraction, 0.05)
        << "the view must depend on the fragment normals";
}

// The layered material replaces the bands: close over the slopes it draws both grass (green
// over red and blue) and rock (grey) in the same view, and the frame is another one than the
// bands'.
TEST_F(LookGLTest, LayeredMaterialDrawsGrassAndRockWhereTheBandsWere) {
    SceneDesc desc;
    desc.post.fxaa = false;
    // Close over the island's slopes, near enough that the material's noise spans pixels.
    const Camera camera = cameraAt({4.0f, 3.2f, 4.0f}, 45.0f, -50.0f);
    const Image layered = render(desc, camera);
    desc.terrain.layeredMaterial = false;
    const Image bands = render(desc, camera);
    int grass = 0;
    int rock = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const int r = channel(layered, x, y, 0);
            const int g = channel(layered, x, y, 1);
            const int b = channel(layered, x, y, 2);
            grass += g > r + 20 && g > b + 20 ? 1 : 0;
            rock += std::abs(r - g) < 12 && std::abs(g - b) < 16 && r > 60 && r < 200 ? 1 : 0;
        }
    }
    EXPECT_GT(grass, width * height / 20) << writeTestOutput(layered, "layered." + tag() + ".png");
    EXPECT_GT(rock, width * height / 20);
    EXPECT_GT(compareImages(layered, bands, 12).outlierFraction, 0.2);
}

TEST_F(LookGLTest, DefaultLookMatchesGolden) {
    const SceneDesc desc;
    EXPECT_TRUE(matchesGolden(render(desc, Camera(desc.cameraDesc())), "scene_default", tag()));
}

TEST_F(LookGLTest, SunAndCloudsMatchGolden) {
    // Facing the default sun, a little above the horizon.
    const Camera sunward = cameraAt({0.0f, 1.0f, 0.0f}, 135.0f, 14.0f);
    EXPECT_TRUE(matchesGolden(render(SceneDesc(), sunward, 5.0), "sky_preetham_sun", tag(),
                              {.meanDifference = 1.0, .outlierFraction = 0.01}));
}

} // namespace
} // namespace terrain::test
