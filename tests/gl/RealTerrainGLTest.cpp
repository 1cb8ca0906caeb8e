// Real-shaped DEMs through the renderer: the fitted camera sees the terrain, holes draw nothing
// in the main pass and cast nothing into the shadow map, and a georeferenced scene with holes
// matches its golden on both back-ends.
#include "support/GdalRaster.hpp"
#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "gl/Framebuffer.hpp"
#include "gl/Gl.hpp"
#include "gl/Texture.hpp"

#include <terrain/Scene.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Terrain.hpp>

#include <filesystem>
#include <vector>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class RealTerrainGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 160;
        height = 120;
        GlTest::SetUp();
        dir = scratchDir("real");
        fs::create_directories(dir);
    }
    void TearDown() override {
        fs::remove_all(dir);
        GlTest::TearDown();
    }

    // A 129 x 129 UTM DEM, 30 m pixels, a hill -20..300 m, and a 40 x 20 nodata rectangle.
    fs::path demWithHole(bool hole = true) const {
        RasterSpec spec;
        spec.width = 129;
        spec.height = 129;
        spec.samples = hillSamples(129, 129, -20.0f, 300.0f);
        spec.nodata = -9999.0;
        for (int i = kHoleRow0; i < kHoleRow0 + (hole ? 20 : 0); ++i) {
            for (int j = kHoleCol0; j < kHoleCol0 + 40; ++j) {
                spec.samples[std::size_t(i) * 129 + std::size_t(j)] = -9999.0f;
            }
        }
        spec.geotransform = {400000.0, 30.0, 0.0, 4500000.0, 0.0, -30.0};
        spec.crs = "EPSG:32631";
        const fs::path path = dir / "dem.tif";
        writeRaster(path, spec);
        return path;
    }

    // The terrain alone, unlit, over black: every non-black pixel is terrain.
    Image terrainOnly(Terrain& terrain, const Camera& camera) {
        glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        FrameInputs frame;
        frame.view.view = camera.viewMatrix();
        frame.view.projection = camera.projectionMatrix(float(width) / float(height));
        frame.view.eye = camera.position();
        frame.view.viewport = {width, height};
        frame.lighting = false;
        terrain.draw(frame);
        return context->readPixels();
    }

    static bool black(const Image& image, int x, int y) {
        const std::size_t i = (std::size_t(y) * std::size_t(image.width()) + std::size_t(x)) * 4;
        return image.u8()[i] == 0 && image.u8()[i + 1] == 0 && image.u8()[i + 2] == 0;
    }

    // Pixel (x, y from the top) of a world point.
    glm::ivec2 pixelOf(const Camera& camera, glm::vec3 world) const {
        const glm::vec4 clip = camera.projectionMatrix(float(width) / float(height)) *
                               camera.viewMatrix() * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return {int((ndc.x * 0.5f + 0.5f) * float(width)),
                int((0.5f - ndc.y * 0.5f) * float(height))};
    }

    static constexpr int kHoleRow0 = 50;
    static constexpr int kHoleCol0 = 40;
    fs::path dir;
};

TEST_F(RealTerrainGLTest, TheFittedCameraSeesTheWholeDem) {
    SceneDesc desc;
    desc.terrain.heightmap = demWithHole(false);
    const Heightfield field = Terrain::loadHeightfield(desc.terrain);
    const SceneDesc fitted = desc.fittedTo(field);
    Camera camera(fitted.cameraDesc());
    Terrain terrain(*context, Heightfield(field), fitted.terrain);
    const Image frame = terrainOnly(terrain, camera);
    std::size_t covered = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            covered += black(frame, x, y) ? 0 : 1;
        }
    }
    const double share = double(covered) / double(width * height);
    EXPECT_GE(share, 0.25) << writeTestOutput(frame, "dem_framed." + tag() + ".png");
    // And all of it: every corner of the field is on screen.
    for (int i : {0, field.height() - 1}) {
        for (int j : {0, field.width() - 1}) {
            const glm::ivec2 p = pixelOf(camera, field.position(i, j));
            EXPECT_TRUE(p.x >= 0 && p.x < width && p.y >= 0 && p.y < height)
                << "corner " << i << ", " << j << " at " << p.x << ", " << p.y;
        }
    }
}

TEST_F(RealTerrainGLTest, HolesDrawNothingAndTheirBordersDraw) {
    SceneDesc desc;
    desc.terrain.heightmap = demWithHole();
    const Heightfield field = Terrain::loadHeightfield(desc.terrain);
    ASSERT_EQ(field.holeCount(), 800u);
    const SceneDesc fitted = desc.fittedTo(field);
    Terrain terrain(*context, Heightfield(field), fitted.terrain);
    // Straight down onto the hole from 4 km up.
    const glm::vec3 centre = field.position(kHoleRow0 + 10, kHoleCol0 + 20);
    Camera camera(fitted.cameraDesc());
    camera.setPose(centre + glm::vec3(0.0f, 4000.0f, 0.0f), 90.0f, -89.0f);
    const Image frame = terrainOnly(terrain, camera);
    writeTestOutput(frame, "dem_hole_top." + tag() + ".png");
    auto at = [&](int i, int j) {
        return pixelOf(camera, {field.position(i, j).x,
                                field.heightAt(field.position(i, j).x, field.position(i, j).z),
                                field.position(i, j).z});
    };
    int checkedInside = 0;
    // Inside the hole (a sample in from its edge, so rasterisation at the edge does not count).
    for (int i = kHoleRow0 + 1; i < kHoleRow0 + 19; i += 3) {
        for (int j = kHoleCol0 + 1; j < kHoleCol0 + 39; j += 3) {
            const glm::ivec2 p = at(i, j);
            ASSERT_TRUE(p.x >= 0 && p.x < width && p.y >= 0 && p.y < height);
            EXPECT_TRUE(black(frame, p.x, p.y))
                << "terrain drawn at hole sample " << i << ", " << j;
            ++checkedInside;
        }
    }
    EXPECT_GT(checkedInside, 50);
    // Two samples outside the hole's cells, all around: terrain.
    for (int j = kHoleCol0 - 3; j <= kHoleCol0 + 42; j += 5) {
        for (int i : {kHoleRow0 - 3, kHoleRow0 + 22}) {
            const glm::ivec2 p = at(i, j);
            EXPECT_FALSE(black(frame, p.x, p.y)) << "no terrain at " << i << ", " << j;
        }
    }
}

TEST_F(RealTerrainGLTest, HolesCastNothingIntoTheShadowMap) {
    SceneDesc desc;
    desc.terrain.heightmap = demWithHole();
    const Heightfield field = Terrain::loadHeightfield(desc.terrain);
    Terrain terrain(*context, Heightfield(field), desc.fittedTo(field).terrain);
    ShadowPass pass(*context, {.resolution = 512});
    LightDesc light;
    light.position = {0.0f, 1000.0f, 1.0f}; // overhead: a map texel lies over its ground
    ASSERT_TRUE(pass.update(terrain, light));
    // Read the depth map back.
    gl::Framebuffer fbo = gl::Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                           pass.depthTextureName(), 0);
    glReadBuffer(GL_NONE);
    std::vector<float> depth(512 * 512);
    glReadPixels(0, 0, 512, 512, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
    auto depthAt = [&](int i, int j) {
        const glm::vec4 clip = pass.lightViewProjection() * glm::vec4(field.position(i, j), 1.0f);
        const glm::vec2 t = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * 512.0f;
        return depth[std::size_t(int(t.y)) * 512 + std::size_t(int(t.x))];
    };
    EXPECT_EQ(depthAt(kHoleRow0 + 10, kHoleCol0 + 20), 1.0f) << "the hole wrote depth";
    EXPECT_EQ(depthAt(kHoleRow0 + 5, kHoleCol0 + 8), 1.0f) << "the hole wrote depth";
    EXPECT_LT(depthAt(kHoleRow0 - 5, kHoleCol0 + 20), 1.0f) << "the ground wrote none";
    EXPECT_LT(depthAt(100, 100), 1.0f) << "the ground wrote none";
}

TEST_F(RealTerrainGLTest, GeoreferencedSceneWithHolesMatchesItsGolden) {
    SceneDesc desc;
    desc.terrain.heightmap = demWithHole();
    Scene scene(*context, desc);
    EXPECT_EQ(scene.desc().water.level, 0.0f) << "sea level for a georeferenced DEM";
    Camera camera(scene.desc().cameraDesc());
    scene.update(camera, 1.0f / 60.0f);
    scene.render(camera);
    EXPECT_TRUE(matchesGolden(context->readPixels(), "scene_dem_holes", tag()));
}

} // namespace
} // namespace terrain::test
