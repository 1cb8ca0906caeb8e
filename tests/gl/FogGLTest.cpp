#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "gl/Gl.hpp"

#include <terrain/Skybox.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace terrain::test {
namespace {

class FogGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 96;
        height = 72;
        GlTest::SetUp();
    }

    FrameInputs frameFor(const FogState& fog) const {
        FrameInputs frame;
        const glm::vec3 eye{-3.0f, 3.0f, -3.0f};
        frame.view.eye = eye;
        frame.view.view = glm::lookAt(eye, glm::vec3(6.4f, 0.0f, 6.4f), glm::vec3(0, 1, 0));
        frame.view.projection =
            glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 100.0f);
        frame.view.viewport = {width, height};
        frame.fog = fog;
        return frame;
    }

    // Draws one surface on a black background; returns the frame and a mask of covered pixels.
    Image draw(const std::function<void(const FrameInputs&)>& surface, const FogState& fog) {
        glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
        glViewport(0, 0, width, height);
        glEnable(GL_FRAMEBUFFER_SRGB);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        surface(frameFor(fog));
        return context->readPixels();
    }

    // Every drawn pixel (alpha written) must be the fog colour, sRGB-encoded.
    void expectAllFog(const Image& image, const FogState& fog, const char* what) {
        auto encode = [](float linear) {
            const float s = linear <= 0.0031308f ? linear * 12.92f
                                                 : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
            return int(std::lround(s * 255.0f));
        };
        int drawn = 0;
        for (std::size_t i = 0; i < image.u8().size(); i += 4) {
            if (image.u8()[i + 3] == 0) {
                continue;
            }
            ++drawn;
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(int(image.u8()[i + std::size_t(c)]), encode(fog.colour[c]), 2)
                    << what << " pixel " << i / 4;
            }
        }
        EXPECT_GT(drawn, 100) << what << " drew too little to test";
    }
};

TEST_F(FogGLTest, FogIsZeroBeforeStartAndOneAfterEndOnEverySurface) {
    Terrain terrain(*context, TerrainDesc{});
    // Opaque water everywhere (no see-through), so every drawn pixel is water.
    Water water(*context, WaterDesc{.depthEffects = false});
    const Skybox sky(*context, {}, glm::normalize(glm::vec3(-10, 6, -10)));
    const FogState off{};
    const FogState farAway{.enabled = true, .start = 500.0f, .end = 600.0f};
    const FogState everywhere{
        .enabled = true, .colour = {0.9f, 0.4f, 0.2f}, .start = 0.0f, .end = 0.01f};

    const std::function<void(const FrameInputs&)> surfaces[2] = {
        [&](const FrameInputs& f) { terrain.draw(f); },
        [&](const FrameInputs& f) { water.draw(f); },
    };
    const char* names[2] = {"terrain", "water"};
    for (int i = 0; i < 2; ++i) {
        const Image none = draw(surfaces[i], off);
        const Image before = draw(surfaces[i], farAway);
        EXPECT_EQ(compareImages(none, before, 0).maxDifference, 0)
            << names[i] << ": fog before its start";
        expectAllFog(draw(surfaces[i], everywhere), everywhere, names[i]);
    }
    // The sky has no distance: fog washes it toward the fog colour at the horizon by skyBlend.
    FogState skyFog = everywhere;
    skyFog.skyBlend = 1.0f;
    const Image horizon = draw(
        [&](const FrameInputs& f) {
            sky.draw(glm::lookAt(glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)),
                     f.view.projection, f.fog);
        },
        skyFog);
    const std::size_t centre =
        (std::size_t(height / 2) * std::size_t(width) + std::size_t(width / 2)) * 4;
    EXPECT_NEAR(horizon.u8()[centre], 243, 3); // 0.9 linear -> 243 sRGB
    EXPECT_NEAR(horizon.u8()[centre + 2], 124, 3);
}

} // namespace
} // namespace terrain::test
