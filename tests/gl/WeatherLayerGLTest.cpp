// WeatherSystem on its own, outside a Scene: soft fog puffs in their low-resolution layer, which
// draw() blends over the caller's frame itself and drawLeavingFogLayer hands back instead.
#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "core/ProceduralTextures.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"

#include <terrain/Camera.hpp>
#include <terrain/WeatherSystem.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace terrain::test {
namespace {

// A frame as Scene makes one for soft particles: a colour target bound alone, and a depth
// texture (cleared to the far plane: nothing in front of the puffs) bound for them to sample.
class WeatherLayerGLTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        colour = gl::Texture::createStorage2D(width, height, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
        depth = gl::Texture::createDepth(width, height, false);
        cleared = gl::Framebuffer::create();
        cleared.attach(GL_COLOR_ATTACHMENT0, colour);
        cleared.attach(GL_DEPTH_ATTACHMENT, depth);
        cleared.checkComplete("weather test frame");
        colourOnly = gl::Framebuffer::create();
        colourOnly.attach(GL_COLOR_ATTACHMENT0, colour);
        colourOnly.checkComplete("weather test colour");
    }

    void TearDown() override {
        // GL objects go while their context still exists.
        colourOnly = {};
        cleared = {};
        depth = {};
        colour = {};
        GlTest::TearDown();
    }

    static WeatherDesc puffs(int downsample) {
        WeatherDesc desc;
        desc.enabled = true;
        desc.rain.count = 1;
        desc.fog.prewarm = true;
        desc.fog.colour = {0.9f, 0.9f, 0.95f, 0.3f};
        desc.fogDownsample = downsample;
        return desc;
    }

    FrameInputs frame() const {
        Camera camera;
        camera.setPose(kEye, 30.0f, -5.0f);
        FrameInputs f;
        const float aspect = float(width) / float(height);
        f.view.view = camera.viewMatrix();
        f.view.projection = camera.projectionMatrix(aspect);
        f.view.eye = kEye;
        f.view.viewport = {width, height};
        f.fog.enabled = false;
        f.sceneDepth = depth.id();
        return f;
    }

    // Clears the frame, lets `draw` draw the particles into its colour alone, reads it back.
    template <class Draw>
    Image render(Draw&& draw) {
        cleared.bind();
        glViewport(0, 0, width, height);
        glClearColor(0.2f, 0.3f, 0.5f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        colourOnly.bind();
        draw();
        Image image(width, height, 4, PixelType::U8);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, colourOnly.id());
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.u8().data());
        return image;
    }

    // Puffs drawn by `four` (in a layer) and `one` (at full resolution) look the same, and draw()
    // leaves the caller's target bound.
    void expectTheLayerToLookLikeFullResolution(const WeatherDesc& one, const WeatherDesc& four);

    static constexpr glm::vec3 kEye{0.0f, 0.5f, 0.0f};
    gl::Texture colour;
    gl::Texture depth;
    gl::Framebuffer cleared;
    gl::Framebuffer colourOnly;
};

TEST_F(WeatherLayerGLTest, DrawBlendsTheLayerOverTheFrameItselfAndRestoresTheCallersTarget) {
    // The procedural sprite is white: its layer holds coverage alone, tinted by the fog colour. A
    // coloured sprite file keeps a layer of colour and coverage.
    const std::filesystem::path dir = scratchDir("fog-sprite");
    std::filesystem::create_directories(dir);
    const std::filesystem::path tintedSprite = dir / "tinted.png";
    Image tinted = detail::fogSprite(128, 11);
    for (std::size_t i = 0; i < tinted.u8().size(); i += 4) {
        tinted.u8()[i + 1] = 160; // sRGB: about a third of the green, linear
        tinted.u8()[i + 2] = 96;
    }
    tinted.save(tintedSprite);
    for (const bool white : {true, false}) {
        SCOPED_TRACE(white ? "white sprite" : "tinted sprite");
        WeatherDesc one = puffs(1);
        WeatherDesc four = puffs(4);
        if (!white) {
            one.fogTexture = four.fogTexture = tintedSprite;
        }
        expectTheLayerToLookLikeFullResolution(one, four);
        const WeatherSystem layered(*context, four, kEye);
        EXPECT_EQ(layered.fogLayerTint(),
                  white ? glm::vec4(0.9f, 0.9f, 0.95f, 1.0f) : glm::vec4(1.0f));
    }
    std::filesystem::remove_all(dir);
}

void WeatherLayerGLTest::expectTheLayerToLookLikeFullResolution(const WeatherDesc& one,
                                                                const WeatherDesc& four) {
    const Image nothing = render([] {});
    const WeatherSystem full(*context, one, kEye);
    const Image atFullResolution = render([&] { full.draw(frame()); });
    const WeatherSystem layered(*context, four, kEye);
    GLint bound = 0;
    GLint viewport[4] = {};
    const Image inLayer = render([&] {
        glViewport(0, 0, width, height);
        layered.draw(frame());
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
        glGetIntegerv(GL_VIEWPORT, viewport);
    });
    EXPECT_EQ(GLuint(bound), colourOnly.id());
    EXPECT_EQ(viewport[2], width);
    EXPECT_EQ(viewport[3], height);
    ASSERT_GT(layered.drawnFogPuffs(), 0u);
    ASSERT_GT(compareImages(atFullResolution, nothing, 6).outlierFraction, 0.3)
        << "the puffs must show";
    // Nothing stands in front of the puffs, so the layer's only difference is its resolution.
    const ImageDifference d = compareImages(inLayer, atFullResolution, 6);
    EXPECT_LT(d.outlierFraction, 0.01);
    EXPECT_LT(d.meanDifference, 1.0);
    // An opaque frame stays opaque under the particles, either way.
    for (const Image* image : {&inLayer, &atFullResolution}) {
        int translucent = 0;
        for (std::size_t i = 3; i < image->u8().size(); i += 4) {
            translucent += image->u8()[i] < 255 ? 1 : 0;
        }
        EXPECT_EQ(translucent, 0);
    }
}

TEST_F(WeatherLayerGLTest, DrawLeavingFogLayerHandsTheLayerBackUnblended) {
    const Image nothing = render([] {});
    const WeatherSystem layered(*context, puffs(4), kEye);
    std::uint32_t layer = 0;
    const Image frameAlone = render([&] { layer = layered.drawLeavingFogLayer(frame()); });
    ASSERT_NE(layer, 0u);
    EXPECT_LT(compareImages(frameAlone, nothing, 6).outlierFraction, 0.001)
        << "the puffs are in the layer, not in the frame";
    // The layer holds them, a quarter of the frame on each side: of the white procedural sprite,
    // their coverage alone (its one channel, read in all four; the tint is the fog colour).
    EXPECT_EQ(layered.fogLayerTint(), glm::vec4(0.9f, 0.9f, 0.95f, 1.0f));
    const gl::Framebuffer reader = gl::Framebuffer::create();
    reader.bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, layer, 0);
    std::vector<float> texels(std::size_t(width / 4) * std::size_t(height / 4));
    glReadPixels(0, 0, width / 4, height / 4, GL_RED, GL_FLOAT, texels.data());
    int covered = 0;
    for (const float coverage : texels) {
        covered += coverage > 0.01f ? 1 : 0;
    }
    EXPECT_GT(covered, int(texels.size()) / 3);
    // Without soft particles (no depth texture) there is no layer: everything is drawn.
    FrameInputs hard = frame();
    hard.sceneDepth = 0;
    const Image drawn = render([&] { layer = layered.drawLeavingFogLayer(hard); });
    EXPECT_EQ(layer, 0u);
    EXPECT_GT(compareImages(drawn, nothing, 6).outlierFraction, 0.3);
}

// Pixels of `a` differing from `b` by more than 6 levels in some channel, in columns [x0, x1).
int differingPixels(const Image& a, const Image& b, int x0, int x1) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = x0; x < x1; ++x) {
            for (int c = 0; c < 3; ++c) {
                const std::size_t i =
                    (std::size_t(y) * std::size_t(a.width()) + std::size_t(x)) * 4;
                if (std::abs(int(a.u8()[i + c]) - int(b.u8()[i + c])) > 6) {
                    ++count;
                    break;
                }
            }
        }
    }
    return count;
}

TEST_F(WeatherLayerGLTest, RainGivenTheFramesFramebufferIsDepthTestedThereAsSoftRainIsSampled) {
    WeatherDesc desc;
    desc.enabled = true;
    desc.rain.count = 40000; // no puffs: nothing has updated the fog
    const WeatherSystem weather(*context, desc, kEye);
    // The left half of the frame is behind a surface at the near plane; the right half is open.
    const auto occludeLeftHalf = [&] {
        cleared.bind();
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, width / 2, height);
        glClearDepth(0.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glClearDepth(1.0);
        glDisable(GL_SCISSOR_TEST);
        colourOnly.bind();
    };
    const Image nothing = render([] {});
    FrameInputs tested = frame();
    tested.sceneFramebuffer = cleared.id();
    GLint bound = 0;
    const Image depthTested = render([&] {
        occludeLeftHalf();
        weather.draw(tested);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    });
    EXPECT_EQ(GLuint(bound), colourOnly.id()) << "the caller's target is bound again";
    const std::size_t drawnTested = weather.drawnRainDrops();
    const Image sampled = render([&] {
        occludeLeftHalf();
        weather.draw(frame());
    });
    ASSERT_GT(drawnTested, 100u);
    EXPECT_EQ(differingPixels(depthTested, nothing, 0, width / 2 - 2), 0)
        << "no drop shows through the surface";
    EXPECT_EQ(differingPixels(sampled, nothing, 0, width / 2 - 2), 0);
    const int open = differingPixels(depthTested, nothing, width / 2 + 2, width);
    EXPECT_GT(open, 100) << "the drops show where nothing is in front of them";
    // Away from surfaces the two ways draw the same drops (the landing fade aside: a drop fades
    // over its last rainSoftDistance units).
    const int openSampled = differingPixels(sampled, nothing, width / 2 + 2, width);
    EXPECT_NEAR(double(open), double(openSampled), 0.1 * double(openSampled));
    EXPECT_LT(differingPixels(depthTested, sampled, width / 2 + 2, width), open / 10);
}

} // namespace
} // namespace terrain::test
