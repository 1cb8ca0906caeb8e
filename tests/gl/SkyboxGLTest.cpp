#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "gl/Gl.hpp"

#include <terrain/Error.hpp>
#include <terrain/Skybox.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class SkyboxGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 64;
        height = 64;
        GlTest::SetUp();
        dir = scratchDir("skybox");
        fs::create_directories(dir);
    }
    void TearDown() override {
        fs::remove_all(dir);
        GlTest::TearDown();
    }

    fs::path writeFace(const std::string& name, int size, std::array<std::uint8_t, 3> rgb) const {
        Image image(size, size, 3, PixelType::U8);
        auto p = image.u8();
        for (std::size_t i = 0; i < p.size(); ++i) {
            p[i] = rgb[i % 3];
        }
        const fs::path path = dir / name;
        image.save(path);
        return path;
    }

    // Centre pixel of the sky seen along `forward` with a 90 degree view.
    std::array<int, 3> look(const Skybox& sky, glm::vec3 forward, glm::vec3 up) const {
        glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
        glViewport(0, 0, width, height);
        glEnable(GL_FRAMEBUFFER_SRGB);
        glClearColor(0, 0, 0, 1);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        sky.draw(glm::lookAt(glm::vec3(0.0f), forward, up),
                 glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f), {});
        const Image frame = context->readPixels();
        const std::size_t centre =
            (std::size_t(height / 2) * std::size_t(width) + std::size_t(width / 2)) * 4;
        return {frame.u8()[centre], frame.u8()[centre + 1], frame.u8()[centre + 2]};
    }

    fs::path dir;
};

TEST_F(SkyboxGLTest, SixFacesLandOnTheirDirections) {
    SkyboxDesc desc;
    desc.scaleRatio = {1.0f, 1.0f, 1.0f};
    const std::array<std::array<std::uint8_t, 3>, 6> colours = {{
        {255, 0, 0},
        {0, 255, 0},
        {0, 0, 255},
        {255, 255, 0},
        {0, 255, 255},
        {255, 0, 255},
    }};
    for (std::size_t i = 0; i < 6; ++i) {
        desc.faces[i] = writeFace("face" + std::to_string(i) + ".png", 8, colours[i]);
    }
    const Skybox sky(*context, desc, {0, 1, 0});
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::size_t i = 0; i < 6; ++i) {
        const glm::vec3 up = i == 2 || i == 3 ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        const auto seen = look(sky, axes[i], up);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(seen[std::size_t(c)], colours[i][std::size_t(c)], 2)
                << "face " << i << " channel " << c;
        }
    }
}

TEST_F(SkyboxGLTest, SkyDepthIsTheFarPlane) {
    const Skybox sky(*context, {}, {0.5f, 0.5f, 0.0f});
    // With the depth buffer cleared just short of the far plane the sky must fail the test
    // everywhere; cleared to 1.0 it must pass everywhere (GL_LEQUAL).
    for (double clearDepth : {0.9999, 1.0}) {
        glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
        glClearColor(0, 0, 0, 1);
        glClearDepth(clearDepth);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        sky.draw(glm::lookAt(glm::vec3(5.0f, 1.0f, 2.0f), glm::vec3(6.0f, 1.0f, 2.0f),
                             glm::vec3(0, 1, 0)),
                 glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f), {});
        const Image frame = context->readPixels();
        int drawn = 0;
        for (std::size_t i = 0; i < frame.u8().size(); i += 4) {
            drawn += frame.u8()[i + 2] > 0 ? 1 : 0;
        }
        EXPECT_EQ(drawn, clearDepth < 1.0 ? 0 : width * height) << "clear depth " << clearDepth;
    }
    glClearDepth(1.0);
}

TEST_F(SkyboxGLTest, MissingBottomFaceIsAllowedAndMismatchedFacesAreNot) {
    SkyboxDesc desc;
    for (std::size_t i = 0; i < 6; ++i) {
        desc.faces[i] = writeFace("f" + std::to_string(i) + ".png", 8, {100, 150, 200});
    }
    desc.faces[3].clear();
    EXPECT_NO_THROW(Skybox(*context, desc, {0, 1, 0}));
    desc.faces[4] = writeFace("big.png", 16, {1, 2, 3});
    try {
        Skybox(*context, desc, {0, 1, 0});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("big.png"), std::string::npos) << e.what();
    }
    desc.faces[1].clear();
    EXPECT_THROW(Skybox(*context, desc, {0, 1, 0}), Error);
}

TEST_F(SkyboxGLTest, ProceduralSunSitsAtTheLight) {
    const glm::vec3 toSun = glm::normalize(glm::vec3(10.0f, 6.0f, 10.0f));
    const Skybox sky(*context, {}, toSun);
    EXPECT_TRUE(sky.isProcedural());
    const auto atSun = look(sky, toSun, {0, 1, 0});
    const auto away = look(sky, glm::normalize(glm::vec3(-10.0f, 6.0f, -10.0f)), {0, 1, 0});
    EXPECT_GT(atSun[0], 250);
    EXPECT_GT(atSun[1], 240);
    EXPECT_LT(away[0], 200) << "away from the sun the sky is blue, not white";
    EXPECT_GT(away[2], away[0]);
}

TEST_F(SkyboxGLTest, EquirectangularPanoramaMapsUpToTheTopRow) {
    // Top half red, bottom half blue, a green column at longitude 0 (+X).
    Image panorama(64, 32, 3, PixelType::F32);
    auto p = panorama.f32();
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 64; ++x) {
            float* px = &p[(std::size_t(y) * 64 + std::size_t(x)) * 3];
            const bool prime = x >= 30 && x <= 33;
            px[0] = y < 16 && !prime ? 1.0f : 0.0f;
            px[1] = prime ? 1.0f : 0.0f;
            px[2] = y >= 16 && !prime ? 1.0f : 0.0f;
        }
    }
    const fs::path path = dir / "panorama.exr";
    panorama.save(path);
    SkyboxDesc desc;
    desc.panorama = path;
    desc.scaleRatio = {1.0f, 1.0f, 1.0f};
    desc.bakedFaceSize = 32;
    const Skybox sky(*context, desc, {0, 1, 0});
    EXPECT_FALSE(sky.isProcedural());
    const auto up = look(sky, {0, 1, 0}, {0, 0, 1});
    const auto down = look(sky, {0, -1, 0}, {0, 0, 1});
    const auto side = look(sky, {-1, 0.2f, 0}, {0, 1, 0});
    EXPECT_GT(up[0], 200);
    EXPECT_LT(up[2], 30);
    EXPECT_GT(down[2], 200);
    EXPECT_LT(down[0], 30);
    EXPECT_GT(side[0], 200) << "slightly above the horizon is the top half";
    const auto prime = look(sky, {1, 0, 0}, {0, 1, 0});
    EXPECT_GT(prime[1], 200) << "longitude 0 of the panorama faces +X";
}

// The sky of `desc` toward (1, 0.25, 1), its sun toward (10, 6, 10), as a 160x90 image.
Image drawSky(GlContext& context, const SkyboxDesc& desc, double time) {
    context.resize({160, 90});
    const Skybox sky(context, desc, glm::normalize(glm::vec3(10.0f, 6.0f, 10.0f)));
    glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
    glViewport(0, 0, 160, 90);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sky.draw(glm::lookAt(glm::vec3(0.0f), glm::normalize(glm::vec3(1.0f, 0.25f, 1.0f)),
                         glm::vec3(0, 1, 0)),
             glm::perspective(glm::radians(70.0f), 160.0f / 90.0f, 0.1f, 100.0f), {}, time);
    return context.readPixels();
}

TEST_F(SkyboxGLTest, GradientSkyMatchesGolden) {
    SkyboxDesc desc;
    desc.model = SkyModel::Gradient;
    EXPECT_TRUE(matchesGolden(drawSky(*context, desc, 0.0), "skybox_procedural", tag()));
}

TEST_F(SkyboxGLTest, PreethamSkyMatchesGolden) {
    EXPECT_TRUE(matchesGolden(drawSky(*context, {}, 3.0), "skybox_preetham", tag(),
                              {.meanDifference = 1.0, .outlierFraction = 0.01}));
}

// Preetham's sky is bluer overhead than at the horizon and brightest around the sun.
TEST_F(SkyboxGLTest, PreethamSkyIsBlueOverheadAndBrightAtTheSun) {
    SkyboxDesc desc;
    desc.clouds = false;
    const glm::vec3 toSun = glm::normalize(glm::vec3(10.0f, 6.0f, 10.0f));
    const Skybox sky(*context, desc, toSun);
    const auto zenith = look(sky, {0.0f, 1.0f, 0.0f}, {1, 0, 0});
    const auto horizonAway = look(sky, glm::normalize(glm::vec3(-1.0f, 0.05f, -1.0f)), {0, 1, 0});
    const auto nearSun = look(sky, glm::normalize(toSun + glm::vec3(0.0f, 0.08f, 0.0f)), {0, 1, 0});
    EXPECT_GT(zenith[2], zenith[0] + 60) << "the zenith is blue";
    EXPECT_GT(horizonAway[0] + horizonAway[1], zenith[0] + zenith[1]) << "the horizon is paler";
    EXPECT_GT(nearSun[0], horizonAway[0]) << "the sky brightens toward the sun";
    const auto atSun = look(sky, toSun, {0, 1, 0});
    EXPECT_GT(atSun[0], 250) << "the disc is drawn at the light";
}

// The Preetham sky gives its light to the ground and follows the sun; other skies have none.
TEST_F(SkyboxGLTest, PreethamSkyLightFollowsTheSun) {
    Skybox sky(*context, {}, glm::normalize(glm::vec3(1.0f, 2.0f, 0.0f)));
    ASSERT_TRUE(sky.hasSkyLight());
    const glm::vec3 high = sky.skyLightFromAbove();
    EXPECT_GT(high.b, high.r);
    EXPECT_GT(sky.skyLightFromBelow().g, 0.0f);
    sky.setSunDirection(glm::normalize(glm::vec3(1.0f, 0.15f, 0.0f)));
    EXPECT_GT(sky.skyLightFromAbove().g, high.g) << "a low sun: the sky's share is larger";
    SkyboxDesc gradient;
    gradient.model = SkyModel::Gradient;
    const Skybox flat(*context, gradient, {0.0f, 1.0f, 0.0f});
    EXPECT_FALSE(flat.hasSkyLight());
    EXPECT_EQ(flat.skyLightFromAbove(), glm::vec3(0.0f));
}

} // namespace
} // namespace terrain::test
