#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "gl/Gl.hpp"

#include <terrain/Error.hpp>
#include <terrain/Scene.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Terrain.hpp>

#include <glm/geometric.hpp>

#include <filesystem>
#include <optional>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class ShadowGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 200;
        height = 200;
        GlTest::SetUp();
    }

    Image renderWithShadows(SceneDesc desc, bool shadows, const Camera& camera) {
        desc.shadow.enabled = shadows;
        desc.reflection.enabled = false;
        Scene scene(*context, desc);
        scene.render(camera);
        return context->readPixels();
    }

    // Pixel (x, y from the top) of a world point, or false when it is off screen.
    bool pixelOf(const Camera& camera, glm::vec3 world, int& x, int& y) const {
        const glm::vec4 clip = camera.projectionMatrix(float(width) / float(height)) *
                               camera.viewMatrix() * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        x = int((ndc.x * 0.5f + 0.5f) * float(width));
        y = int((0.5f - ndc.y * 0.5f) * float(height));
        return x > 2 && y > 2 && x < width - 3 && y < height - 3;
    }

    static int brightness(const Image& image, int x, int y) {
        const std::size_t i = (std::size_t(y) * std::size_t(image.width()) + std::size_t(x)) * 4;
        return int(image.u8()[i]) + int(image.u8()[i + 1]) + int(image.u8()[i + 2]);
    }
};

// How far below the terrain the ray from `p` toward the light dips, past its first 0.3 units
// (> 0: by that much in shadow; < 0: it clears the terrain by at least that much).
float occlusion(const Heightfield& field, glm::vec3 p, glm::vec3 toLight) {
    float deepest = -1e9f;
    for (float t = 0.3f; t < 20.0f; t += 0.02f) {
        const glm::vec3 q = p + toLight * t;
        if (q.x < 0 || q.z < 0 || q.x > field.worldWidth() || q.z > field.worldDepth()) {
            break;
        }
        deepest = std::max(deepest, field.heightAt(q.x, q.z) - q.y);
    }
    return deepest;
}

TEST_F(ShadowGLTest, LeeOfAMountainIsDarkerAndLitGroundIsUnchanged) {
    // The reference look: its higher sun leaves ground that is clearly lit or clearly in a lee
    // (the default low sun leaves too little of either), and without tone mapping and haze a
    // shadow's share of the light shows as it is in the frame's values.
    const SceneDesc desc = SceneDesc().withReferenceLook();
    Camera camera;
    camera.setPose({6.4f, 16.0f, 6.4f}, 0.0f, -89.0f); // straight down on the whole island
    const Image on = renderWithShadows(desc, true, camera);
    const Image off = renderWithShadows(desc, false, camera);
    writeTestOutput(on, "shadow_lee_on." + tag() + ".png");
    writeTestOutput(off, "shadow_lee_off." + tag() + ".png");

    Scene probe(*context, desc);
    const Heightfield& field = probe.terrain().heightfield();
    const glm::vec3 toLight = desc.light.toLight();
    // A sample counts only when its neighbours agree, so a pixel off by one still lands on
    // ground of the same kind.
    enum class Kind { Shadowed, Lit, Unclear };
    auto kindOf = [&](int i, int j) {
        const glm::vec3 p = field.position(i, j);
        const glm::vec3 n = field.normal(i, j);
        if (p.y < desc.water.level + 0.2f || glm::dot(n, toLight) < 0.3f || n.y < 0.6f) {
            return Kind::Unclear; // water, ground turned from the light, or steep
        }
        const float dip = occlusion(field, p, toLight);
        return dip > 0.3f ? Kind::Shadowed : dip < -0.2f ? Kind::Lit : Kind::Unclear;
    };
    int shadowed = 0;
    int lit = 0;
    for (int i = 8; i < field.height() - 8; i += 4) {
        for (int j = 8; j < field.width() - 8; j += 4) {
            const Kind kind = kindOf(i, j);
            if (kind == Kind::Unclear || kindOf(i - 2, j) != kind || kindOf(i + 2, j) != kind ||
                kindOf(i, j - 2) != kind || kindOf(i, j + 2) != kind) {
                continue;
            }
            int x = 0;
            int y = 0;
            if (!pixelOf(camera, field.position(i, j), x, y)) {
                continue;
            }
            if (kind == Kind::Shadowed) {
                EXPECT_LT(brightness(on, x, y), brightness(off, x, y) * 0.8)
                    << "sample " << i << "," << j;
                ++shadowed;
            } else {
                EXPECT_NEAR(brightness(on, x, y), brightness(off, x, y), 6)
                    << "sample " << i << "," << j;
                ++lit;
            }
        }
    }
    EXPECT_GT(shadowed, 5) << "the test found too few shadowed points to mean anything";
    EXPECT_GT(lit, 20);
}

// A PCF kernel (shadow.pcfRadius > 0) widens the shadows' soft edges and leaves the rest: its
// program variant has the kernel compiled in, where radius 0's has the single tap alone.
TEST_F(ShadowGLTest, APcfKernelSoftensTheShadowsEdgesOnly) {
    SceneDesc desc = SceneDesc().withReferenceLook();
    Camera camera;
    camera.setPose({6.4f, 16.0f, 6.4f}, 0.0f, -89.0f);
    const Image single = renderWithShadows(desc, true, camera);
    desc.shadow.pcfRadius = 2;
    const Image kernel = renderWithShadows(desc, true, camera);
    writeTestOutput(kernel, "shadow_pcf2." + tag() + ".png");
    const ImageDifference d = compareImages(single, kernel, 6);
    EXPECT_GT(d.outlierFraction, 0.001) << "the 5 x 5 kernel changed no edge";
    EXPECT_LT(d.outlierFraction, 0.1) << "the kernel changed more than the shadows' edges";
    EXPECT_LT(d.meanDifference, 1.0);
}

TEST_F(ShadowGLTest, FlatPlaneLitAt45DegreesHasNoAcne) {
    const fs::path dir = scratchDir("shadow");
    fs::create_directories(dir);
    Image flat(65, 65, 1, PixelType::F32); // float source: heights as stored, all 0
    flat.save(dir / "flat.exr");
    SceneDesc desc;
    desc.terrain.heightmap = dir / "flat.exr";
    desc.terrain.heightfield.horizontalScale = 0.2f;
    desc.light.position = {-7.0710678f, 10.0f, -7.0710678f}; // 45 degrees above the horizon
    Camera camera;
    camera.setPose({-2.0f, 4.0f, -2.0f}, 45.0f, -30.0f);
    const Image on = renderWithShadows(desc, true, camera);
    const Image off = renderWithShadows(desc, false, camera);
    fs::remove_all(dir);
    const ImageDifference d = compareImages(on, off, 2);
    EXPECT_LE(d.maxDifference, 2) << "a flat plane cannot shadow itself: any difference is acne";
    EXPECT_TRUE(matchesGolden(on, "shadow_flat_plane", tag()));
}

// A terrain made where an old one was (the same address) is another terrain: its shadow map
// must be rendered, not taken from the old one's cache.
TEST_F(ShadowGLTest, ANewTerrainAtAnOldOnesAddressGetsItsOwnShadowMap) {
    ShadowPass pass(*context, {});
    const LightDesc light;
    std::optional<Terrain> terrain;
    terrain.emplace(*context, TerrainDesc{});
    const Terrain* first = &*terrain;
    const std::uint64_t version = terrain->contentVersion();
    EXPECT_TRUE(pass.update(*terrain, light));
    terrain.reset();
    terrain.emplace(*context, TerrainDesc{.island = {.seed = 5}});
    ASSERT_EQ(&*terrain, first) << "the test needs the same address";
    EXPECT_NE(terrain->contentVersion(), version);
    EXPECT_TRUE(pass.update(*terrain, light)) << "the new terrain's map was not rendered";
}

TEST_F(ShadowGLTest, ShadowMapIsRenderedOnlyWhenSomethingChanges) {
    Terrain terrain(*context, TerrainDesc{});
    ShadowPass pass(*context, {});
    LightDesc light;
    EXPECT_TRUE(pass.update(terrain, light));
    EXPECT_FALSE(pass.update(terrain, light));
    EXPECT_EQ(pass.renderCount(), 1u);
    light.position = {-10.0f, 8.0f, -10.0f};
    EXPECT_TRUE(pass.update(terrain, light)) << "the light moved";
    EXPECT_EQ(pass.renderCount(), 2u);
    Terrain other(*context, TerrainDesc{.island = {.seed = 3}});
    EXPECT_TRUE(pass.update(other, light)) << "another terrain";
    EXPECT_EQ(pass.renderCount(), 3u);

    // Through a Scene: neither steady frames nor a camera flying across the island (through
    // every LOD level) re-render; the casters depend on the map, not on the camera.
    Scene scene(*context, {});
    Camera camera;
    for (int i = 0; i < 8; ++i) {
        camera.setPose({-3.0f + 1.5f * float(i), 0.5f + 0.4f * float(i), 6.4f}, 45.0f, -20.0f);
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
    }
    EXPECT_EQ(scene.shadow().renderCount(), 1u);
}

TEST_F(ShadowGLTest, ShadowPassRestoresTheCallersTarget) {
    Terrain terrain(*context, TerrainDesc{});
    ShadowPass pass(*context, {.resolution = 256});
    glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
    glViewport(5, 6, 70, 80);
    pass.update(terrain, LightDesc{});
    GLint bound = 0;
    GLint viewport[4] = {};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(GLuint(bound), context->defaultFramebuffer());
    EXPECT_EQ(viewport[0], 5);
    EXPECT_EQ(viewport[3], 80);
}

TEST(ShadowDescTest, InvalidValuesNameTheField) {
    try {
        ShadowDesc{.resolution = 0}.validate();
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("shadow.resolution"), std::string::npos);
    }
    EXPECT_THROW(ShadowDesc{.pcfRadius = 9}.validate(), Error);
}

} // namespace
} // namespace terrain::test
