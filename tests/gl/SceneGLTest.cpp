#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include <terrain/Error.hpp>
#include <terrain/GlObjectCount.hpp>
#include <terrain/Scene.hpp>
#include <terrain/WeatherSystem.hpp>

#include "gl/Framebuffer.hpp"
#include "render/LowResolutionLayer.hpp"
#include "render/MainPass.hpp"
#include "render/PassWarmUp.hpp"
#include "render/PostProcess.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <utility>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class SceneGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 160;
        height = 120;
        GlTest::SetUp();
    }

    // Renders `frames` frames at 1/60 s (the first at `time`) and returns the last.
    Image render(Scene& scene, Camera& camera, int frames = 1) {
        for (int i = 0; i < frames; ++i) {
            if (i > 0) {
                scene.update(camera, 1.0f / 60.0f);
            }
            scene.render(camera);
        }
        return context->readPixels();
    }

    static Camera cameraAt(glm::vec3 position, float yaw, float pitch) {
        Camera camera;
        camera.setPose(position, yaw, pitch);
        return camera;
    }
};

// Turning the wireframe off does not clear another debug view.
TEST_F(SceneGLTest, WireframeOffKeepsTheLodColours) {
    Scene scene(*context, SceneDesc{});
    scene.terrain().setDebugView(TerrainDebugView::LodLevels);
    scene.setWireframe(false);
    EXPECT_EQ(scene.terrain().debugView(), TerrainDebugView::LodLevels);
    scene.setWireframe(true);
    EXPECT_TRUE(scene.wireframe());
    scene.setWireframe(false);
    EXPECT_EQ(scene.terrain().debugView(), TerrainDebugView::None);
}

// Programs compiled for the features each draw uses (GlContext::setShaderVariants, the default)
// draw what the programs that branch on uniforms draw: the default scene with the weather on
// (the post pass composes the particle layer), one with the alternatives of each program
// switched the other way (the gradient sky among them), and one with a shadow PCF kernel (and a
// Preetham sky without clouds, a terrain with a specular highlight).
TEST_F(SceneGLTest, ShaderVariantsDrawWhatTheUniformBranchesDraw) {
    SceneDesc modern;
    modern.weather.enabled = true;
    modern.weather.fog.prewarm = true; // puffs in the first frame, in their layer
    SceneDesc others = modern;
    others.terrain.layeredMaterial = false;
    others.terrain.fragmentNormals = false;
    others.water.microfacet = false;
    others.water.refraction = false;
    others.water.fresnel = false;
    others.post.fxaa = false;
    others.post.toneMapping = ToneMapping::None;
    others.shadow.enabled = false;
    others.skybox.model = SkyModel::Gradient; // no sun disc, no clouds drawn over the cube
    SceneDesc kernel;
    kernel.shadow.pcfRadius = 1;
    kernel.skybox.clouds = false;   // Preetham's sun disc alone
    kernel.terrain.specular = 0.5f; // the terrain's highlight compiled in
    const std::pair<const char*, const SceneDesc*> cases[] = {
        {"modern", &modern}, {"others", &others}, {"kernel", &kernel}};
    for (const auto& [name, descPtr] : cases) {
        const SceneDesc& desc = *descPtr;
        Scene scene(*context, desc);
        Camera camera(desc.cameraDesc());
        context->setShaderVariants(false);
        const Image branched = render(scene, camera);
        context->setShaderVariants(true);
        EXPECT_TRUE(context->shaderVariants());
        const Image fixed = render(scene, camera);
        const ImageDifference d = compareImages(branched, fixed, 2);
        EXPECT_LE(d.maxDifference, 2) << name;
        EXPECT_EQ(d.outlierFraction, 0.0) << name;
    }
}

// The reflection pass sets the depth state it draws with: the first frame of a scene without
// shadows (whose pass would have set it first) drew the reflection with GL's initial state, the
// depth test off, and the island's reflection showed its far side through (1% of the pixels).
TEST_F(SceneGLTest, TheFirstFrameWithoutShadowsIsTheFrameAfterIt) {
    SceneDesc desc;
    desc.shadow.enabled = false;
    Scene scene(*context, desc);
    Camera camera(desc.cameraDesc());
    const Image first = render(scene, camera);
    const Image second = render(scene, camera);
    EXPECT_EQ(compareImages(first, second, 0).maxDifference, 0);
}

TEST_F(SceneGLTest, DefaultIslandMatchesGolden) {
    const SceneDesc desc;
    Scene scene(*context, desc);
    Camera camera(desc.cameraDesc());
    EXPECT_TRUE(matchesGolden(render(scene, camera), "scene_default", tag()));
}

TEST_F(SceneGLTest, LodLevelsWireframeMatchesGolden) {
    Scene scene(*context, {});
    scene.terrain().setDebugView(TerrainDebugView::LodLevels);
    Camera camera = cameraAt({-2.0f, 6.0f, -2.0f}, 45.0f, -35.0f);
    const Image levels = render(scene, camera);
    EXPECT_TRUE(matchesGolden(levels, "scene_lod_levels", tag()));
    scene.terrain().setDebugView(TerrainDebugView::Wireframe);
    EXPECT_TRUE(matchesGolden(render(scene, camera), "scene_wireframe", tag(),
                              {.meanDifference = 1.0, .outlierFraction = 0.01}));
}

TEST_F(SceneGLTest, CalmWaterReflectsTheIsland) {
    SceneDesc desc;
    desc.weather.enabled = false;
    Scene scene(*context, desc);
    Camera camera =
        cameraAt({-4.0f, -0.4f, 6.4f}, 0.0f, 2.0f); // low over the water, facing the island
    const Image withReflection = render(scene, camera);
    EXPECT_TRUE(matchesGolden(withReflection, "scene_calm_water", tag()));
    desc.reflection.enabled = false;
    Scene flat(*context, desc);
    const Image without = render(flat, camera);
    const ImageDifference d = compareImages(withReflection, without, 8);
    EXPECT_GT(d.outlierFraction, 0.02) << "the planar reflection must show in the water";
}

// The planar reflection shows the terrain's shadows, as the main view does: it draws the
// terrain with the main pass's program (one compile fewer in the first frame), shadow lookup
// included. Turning the shadows off brightens part of it (the reflected terrain is dark, and
// small at half resolution, so a few dozen pixels by a few levels) and darkens at most a pixel
// or two, by rounding.
TEST_F(SceneGLTest, TheReflectionShowsTheTerrainsShadows) {
    SceneDesc desc;
    desc.weather.enabled = false;
    ASSERT_TRUE(desc.shadow.enabled);
    // Low over the water north-east of the island, facing the slopes its peaks shade.
    const Camera camera = cameraAt({16.0f, 0.5f, 16.0f}, -135.0f, 0.0f);
    auto reflection = [&](const SceneDesc& d) {
        Scene scene(*context, d);
        Camera c = camera;
        render(scene, c);
        return scene.reflection().readColour();
    };
    const Image shadowed = reflection(desc);
    desc.shadow.enabled = false;
    const Image lit = reflection(desc);
    ASSERT_EQ(shadowed.width(), lit.width());
    ASSERT_EQ(shadowed.height(), lit.height());
    const auto a = shadowed.u8();
    const auto b = lit.u8();
    const int channels = shadowed.channels();
    std::size_t darker = 0;
    std::size_t brighter = 0;
    const std::size_t pixels = std::size_t(shadowed.width()) * std::size_t(shadowed.height());
    for (std::size_t p = 0; p < pixels; ++p) {
        int difference = 0;
        for (int c = 0; c < 3; ++c) {
            difference += int(b[p * channels + c]) - int(a[p * channels + c]);
        }
        darker += difference > 2 ? 1 : 0;
        brighter += difference < -2 ? 1 : 0;
    }
    // 37 of its 80x60 pixels here; none when the reflection drew without the shadow map.
    EXPECT_GT(darker, 15u) << "shadows must darken the reflected terrain "
                           << writeTestOutput(shadowed, "reflection_shadowed.png") << " "
                           << writeTestOutput(lit, "reflection_lit.png");
    EXPECT_LE(brighter, 2u) << "shadows only darken (a pixel or two may round the other way)";
}

TEST_F(SceneGLTest, WavesAtAFixedTimeMatchGolden) {
    SceneDesc desc;
    desc.water.waves = GerstnerWaves::referencePreset(0.3f);
    Scene scene(*context, desc);
    scene.setTime(2.5);
    Camera camera = cameraAt({-6.0f, 1.0f, -6.0f}, 45.0f, -12.0f);
    const Image waves = render(scene, camera);
    EXPECT_TRUE(matchesGolden(waves, "scene_waves_t2.5", tag()));
    scene.water().setWaves(GerstnerWaves::referencePreset(0.0f));
    const ImageDifference d = compareImages(waves, render(scene, camera), 8);
    EXPECT_GT(d.outlierFraction, 0.02) << "waves must change the water";
}

TEST_F(SceneGLTest, WeatherAtAFixedSeedMatchesGolden) {
    SceneDesc desc;
    desc.weather.enabled = true;
    desc.weather.fog.prewarm = true;
    Scene scene(*context, desc);
    Camera camera(desc.cameraDesc());
    const Image rainy = render(scene, camera, 30);
    EXPECT_TRUE(matchesGolden(rainy, "scene_weather", tag(),
                              {.meanDifference = 1.0, .outlierFraction = 0.01}));
    scene.weather().setEnabled(false);
    const ImageDifference d = compareImages(rainy, render(scene, camera), 8);
    EXPECT_GT(d.outlierFraction, 0.01) << "weather must show";
}

TEST_F(SceneGLTest, LightingToggleFallsBackToBaseColour) {
    // The reference look: its sun at (-10, 6, -10), where the camera below looks for the cube,
    // and no bright sun disc behind the cube.
    Scene scene(*context, SceneDesc().withReferenceLook());
    Camera camera(SceneDesc().cameraDesc());
    const Image lit = render(scene, camera);
    scene.setLighting(false);
    const Image unlit = render(scene, camera);
    EXPECT_GT(compareImages(lit, unlit, 8).outlierFraction, 0.05);
    scene.setLightMarker(true);
    Camera atLight = cameraAt({-6.0f, 5.0f, -6.0f}, 225.0f, 15.0f); // looking toward (-10, 6, -10)
    const Image marker = render(scene, atLight);
    scene.setLightMarker(false);
    EXPECT_GT(compareImages(marker, render(scene, atLight), 8).outlierFraction, 0.005)
        << "the light cube shows";
}

TEST_F(SceneGLTest, PointLightLightsTheSideItIsOn) {
    // From (16, 4, 16) we see the island's +x+z side, away from the reference sun at (-10, 6, -10).
    Camera camera = cameraAt({16.0f, 4.0f, 16.0f}, 225.0f, -12.0f);
    auto centreBrightness = [&](const Image& image) {
        long sum = 0;
        // The island's slopes fill this part of the frame (rows 42%-70%, columns 38%-62%).
        for (int y = height * 42 / 100; y < height * 70 / 100; ++y) {
            for (int x = width * 38 / 100; x < width * 62 / 100; ++x) {
                const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
                sum += image.u8()[i] + image.u8()[i + 1] + image.u8()[i + 2];
            }
        }
        return sum;
    };
    SceneDesc desc = SceneDesc().withReferenceLook();
    Scene sun(*context, desc);
    const long sunSide = centreBrightness(render(sun, camera));
    desc.light.directional = false;
    desc.light.position = {14.0f, 3.0f, 14.0f};
    Scene point(*context, desc);
    const long pointSide = centreBrightness(render(point, camera));
    EXPECT_GT(pointSide, sunSide * 13 / 10) << "the point light faces the slopes we see";
}

TEST_F(SceneGLTest, SurvivesResizes) {
    Scene scene(*context, {});
    Camera camera(SceneDesc().cameraDesc());
    render(scene, camera);
    context->resize({97, 53});
    const Image small = render(scene, camera);
    EXPECT_EQ(small.width(), 97);
    EXPECT_EQ(small.height(), 53);
    context->resize({width, height});
    EXPECT_TRUE(matchesGolden(render(scene, camera), "scene_default", tag()));
}

TEST_F(SceneGLTest, DestroyingASceneFreesEveryGlObject) {
    const std::int64_t before = liveGlObjectCount();
    for (int i = 0; i < 3; ++i) {
        Scene scene(*context, {});
        Camera camera;
        scene.render(camera);
        EXPECT_GT(liveGlObjectCount(), before);
    }
    EXPECT_EQ(liveGlObjectCount(), before);
}

// The passes that need no terrain are drawn once while the field loads (a driver compiling at
// the first draw does it then): the water's program, its reflection's target and the copy of the
// scene it refracts all exist when the Scene is built, so the first frame of a scene with water
// makes no more GL objects than one without (the terrain's programs, in both).
TEST_F(SceneGLTest, TheWaterIsReadyBeforeTheFirstFrame) {
    SceneDesc desc;
    ASSERT_TRUE(desc.water.enabled && desc.reflection.enabled && desc.water.refraction);
    auto madeByTheFirstFrame = [&](bool water) {
        desc.water.enabled = water;
        Scene scene(*context, desc);
        const std::int64_t built = liveGlObjectCount();
        Camera camera(scene.desc().cameraDesc());
        scene.render(camera);
        return liveGlObjectCount() - built;
    };
    const std::int64_t withoutWater = madeByTheFirstFrame(false);
    EXPECT_GT(withoutWater, 0) << "the terrain's programs are made at its first draw";
    EXPECT_EQ(madeByTheFirstFrame(true), withoutWater);
}

// The warm-up draws the post pass in the variant the first frame draws: over the fog puffs'
// layer, as the weather leaves it, when the weather starts with puffs alive; without one when it
// starts without them. A second variant would be compiled in the first frame.
TEST_F(SceneGLTest, ThePostPassIsWarmedUpAsTheFirstFrameDrawsIt) {
    for (const bool prewarm : {true, false}) {
        SCOPED_TRACE(prewarm ? "prewarmed fog" : "no puffs yet");
        SceneDesc desc;
        desc.weather.enabled = true;
        desc.weather.fog.prewarm = prewarm;
        Skybox sky(*context, desc.skybox, desc.light.toLight());
        ReflectionPass reflection(*context, desc.reflection);
        ShadowPass shadow(*context, desc.shadow);
        Water water(*context, desc.water);
        detail::PostProcess post(*context, desc.post);
        detail::warmUpPassesWithoutTheTerrain(*context, desc, sky, reflection, shadow, water, post);
        ASSERT_EQ(post.variantCount(), 1u);

        // The first frame's particles and post pass, drawn by the steps Scene::render takes.
        WeatherSystem weather(*context, desc.weather, desc.camera.position,
                              [](float, float) { return -100.0f; });
        const Camera camera(desc.cameraDesc());
        const Extent size = context->framebufferSize();
        detail::beginMainPass(*context, post, size);
        FrameInputs frame;
        frame.view = detail::mainViewOf(camera, size);
        const GLuint layer = detail::drawWeather(weather, post, frame);
        EXPECT_EQ(layer != 0, prewarm) << weather.drawnFogPuffs() << " puffs drawn";
        post.finish(context->defaultFramebuffer(), layer, weather.fogLayerTint());
        EXPECT_EQ(post.variantCount(), 1u);
    }
}

// The copy of the frame under the water is of the whole frame, whatever scissor is on (the
// warm-up draws scissored to a pixel), and leaves the scissor as it was.
TEST_F(SceneGLTest, TheSceneCopyIsOfTheWholeFrameWhateverTheScissor) {
    detail::PostProcess post(*context, PostDesc{});
    const Extent size = context->framebufferSize();
    post.begin(size);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    post.copyScene();
    EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    const gl::Framebuffer reader = gl::Framebuffer::create();
    reader.bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, post.sceneColour(),
                           0);
    float far[4] = {0.0f, 0.0f, 0.0f, 0.0f}; // the corner away from the scissor's pixel
    glReadPixels(size.width - 1, size.height - 1, 1, 1, GL_RGBA, GL_FLOAT, far);
    EXPECT_FLOAT_EQ(far[0], 0.25f);
    EXPECT_FLOAT_EQ(far[1], 0.5f);
    EXPECT_FLOAT_EQ(far[2], 0.75f);
}

// Binding the fog puffs' layer clears all of it, whatever scissor is on, and leaves the scissor on.
TEST_F(SceneGLTest, BindingTheParticleLayerClearsAllOfItWhateverTheScissor) {
    detail::LowResolutionLayer layer(*context);
    ASSERT_TRUE(layer.resize(context->framebufferSize(), 4, /*coverageOnly=*/true));
    layer.bind();
    const float covered[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, covered);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    layer.bind();
    EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    float far = -1.0f; // the texel away from the scissor's pixel
    glReadPixels(viewport[2] - 1, viewport[3] - 1, 1, 1, GL_RED, GL_FLOAT, &far);
    EXPECT_EQ(far, 0.0f);
}

TEST_F(SceneGLTest, BadDescIsAnErrorNamingTheField) {
    SceneDesc desc;
    desc.water.grid = 0;
    try {
        Scene scene(*context, desc);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("water.grid"), std::string::npos) << e.what();
    }
    desc = {};
    desc.terrain.heightmap = "/no/such/heightmap.png";
    try {
        Scene scene(*context, desc);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/no/such/heightmap.png"), std::string::npos)
            << e.what();
    }
}

TEST_F(SceneGLTest, ReferenceSceneMatchesGolden) {
    const fs::path seed = TERRAIN_SEED_ASSETS_DIR;
    if (!fs::exists(seed / "heightmap.bmp")) {
        GTEST_SKIP() << "the reference engine's assets are not at " << seed;
    }
    SceneDesc desc = SceneDesc::referenceAssets(seed);
    desc.weather.enabled = true;
    desc.water.waves = GerstnerWaves::referencePreset(0.2f);
    Scene scene(*context, desc);
    Camera camera(desc.cameraDesc());
    EXPECT_TRUE(matchesGolden(render(scene, camera, 10), "scene_reference", tag(),
                              {.meanDifference = 1.0, .outlierFraction = 0.01}));
}

} // namespace
} // namespace terrain::test
