// SceneDesc::fittedTo: the defaults the island's scale set follow the terrain; given values stay.
#include "BadInputSupport.hpp"
#include "support/GdalRaster.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/SceneDesc.hpp>

#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

namespace terrain::test {
namespace {

TEST(SceneFit, TheIslandGetsExactlyTheReferencesNumbers) {
    const SceneDesc desc;
    const SceneDesc fitted = desc.fittedTo(generateIsland({}));
    EXPECT_EQ(fitted.camera.position.value(), glm::vec3(-3.0f, 3.0f, -3.0f));
    EXPECT_EQ(fitted.camera.yaw.value(), 45.0f);
    EXPECT_EQ(fitted.camera.pitch.value(), -10.0f);
    EXPECT_EQ(fitted.camera.maxSpeed.value(), 10.0f);
    EXPECT_EQ(fitted.camera.farPlane.value(), 100.0f);
    EXPECT_EQ(fitted.light.position.value(), glm::vec3(-9.0f, 4.5f, 9.0f));
    EXPECT_EQ(fitted.skybox.hazeDistance.value(), 200.0f);
    EXPECT_EQ(fitted.water.level.value(), -1.0f);
    EXPECT_EQ(fitted.water.horizontalScale.value(), 200.0f);
    EXPECT_EQ(fitted.weather.rain.spawnHeight.value(), 10.0f);
    EXPECT_EQ(fitted.weather.distanceFog.end.value(), 60.0f);
    EXPECT_NEAR(fitted.terrain.coastHeight.value(), -0.8f, 1e-5f);
    EXPECT_NEAR(fitted.terrain.snowHeight.value(), 1.9f, 1e-5f);
    // Resolved: every value is given now, so saving it pins the run.
    EXPECT_FALSE(desc.camera.maxSpeed.given());
    EXPECT_TRUE(fitted.camera.maxSpeed.given());
    EXPECT_NE(fitted.toJson().find("\"maxSpeed\": 10.0"), std::string::npos);
    EXPECT_NE(desc.toJson().find("\"maxSpeed\": null"), std::string::npos);
}

TEST(SceneFit, ADemScalesDistancesWithItsExtentAndColoursWithItsRelief) {
    const ScratchDir dir;
    RasterSpec spec;
    spec.width = 257;
    spec.height = 129;
    spec.samples = hillSamples(257, 129, -10.0f, 900.0f);
    spec.geotransform = {400000.0, 50.0, 0.0, 4500000.0, 0.0, -50.0}; // 12.8 km x 6.4 km
    writeRaster(dir / "dem.tif", spec);
    SceneDesc desc;
    desc.terrain.heightmap = dir / "dem.tif";
    desc.camera.maxSpeed = 42.0f; // given: kept
    const Heightfield field = Heightfield::load(desc.terrain.heightmap);
    const SceneDesc f = desc.fittedTo(field);
    const float k = 12800.0f / 12.8f; // 1000
    EXPECT_EQ(f.camera.maxSpeed.value(), 42.0f);
    EXPECT_FLOAT_EQ(f.camera.farPlane.value(), 100.0f * k);
    EXPECT_FLOAT_EQ(f.camera.nearPlane.value(), 0.1f * k);
    EXPECT_FLOAT_EQ(f.weather.distanceFog.start.value(), 20.0f * k);
    EXPECT_FLOAT_EQ(f.water.horizontalScale.value(), 200.0f * k);
    EXPECT_FLOAT_EQ(f.light.markerSize.value(), 0.5f * k);
    EXPECT_EQ(f.water.level.value(), 0.0f) << "sea level for a georeferenced DEM";
    // Sand and snow at the island's share of the 900 m above the sea.
    EXPECT_NEAR(f.terrain.coastHeight.value(), 900.0f * 0.2f / 3.6f, 1e-2f);
    EXPECT_NEAR(f.terrain.snowHeight.value(), 900.0f * 2.9f / 3.6f, 1e-2f);
    EXPECT_NEAR(f.water.depthFalloff.value(), 3.0f * 3.6f / 900.0f, 1e-6f);
    // The sun's direction does not change.
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(f.light.toLight()[axis], desc.light.toLight()[axis], 1e-6f);
    }
    // The camera sees every sample, on a 4:3 screen.
    const Camera camera(f.cameraDesc());
    const glm::mat4 vp = camera.projectionMatrix(4.0f / 3.0f) * camera.viewMatrix();
    for (int i = 0; i < field.height(); i += 4) {
        for (int j = 0; j < field.width(); j += 4) {
            const glm::vec4 c = vp * glm::vec4(field.position(i, j), 1.0f);
            ASSERT_GT(c.w, 0.0f);
            ASSERT_LE(std::abs(c.x / c.w), 1.0f) << i << ", " << j;
            ASSERT_LE(std::abs(c.y / c.w), 1.0f) << i << ", " << j;
        }
    }
}

TEST(SceneFit, NodataAroundTheLandDoesNotCount) {
    const ScratchDir dir;
    RasterSpec spec;
    spec.width = 201;
    spec.height = 201;
    spec.samples = hillSamples(201, 201, 0.0f, 500.0f);
    spec.nodata = -9999.0;
    // Only a 51 x 51 block in the middle has data.
    for (int i = 0; i < 201; ++i) {
        for (int j = 0; j < 201; ++j) {
            if (i < 75 || i > 125 || j < 75 || j > 125) {
                spec.samples[std::size_t(i) * 201 + std::size_t(j)] = -9999.0f;
            }
        }
    }
    spec.geotransform = {400000.0, 10.0, 0.0, 4500000.0, 0.0, -10.0};
    writeRaster(dir / "land.tif", spec);
    SceneDesc desc;
    desc.terrain.heightmap = dir / "land.tif";
    const SceneDesc f = desc.fittedTo(Heightfield::load(desc.terrain.heightmap));
    // 500 m of land, not 2 km of raster.
    EXPECT_FLOAT_EQ(f.camera.farPlane.value(), 100.0f * 500.0f / 12.8f);
}

TEST(SceneFit, AGivenPositionLooksAtTheTerrain) {
    const ScratchDir dir;
    RasterSpec spec;
    spec.width = 65;
    spec.height = 65;
    spec.samples = hillSamples(65, 65, 0.0f, 100.0f);
    spec.geotransform = {400000.0, 10.0, 0.0, 4500000.0, 0.0, -10.0};
    writeRaster(dir / "dem.tif", spec);
    SceneDesc desc;
    desc.terrain.heightmap = dir / "dem.tif";
    desc.camera.position = {0.0f, 300.0f, 1000.0f}; // south of the centre, above it
    const SceneDesc f = desc.fittedTo(Heightfield::load(desc.terrain.heightmap));
    EXPECT_EQ(f.camera.position.value(), glm::vec3(0.0f, 300.0f, 1000.0f));
    EXPECT_NEAR(f.camera.yaw.value(), -90.0f, 1e-3f); // looking north, toward -z
    EXPECT_LT(f.camera.pitch.value(), 0.0f);
}

TEST(SceneFit, TheReferenceSceneIsPinned) {
    const SceneDesc reference = SceneDesc::referenceAssets("/nowhere");
    EXPECT_TRUE(reference.camera.position.given());
    EXPECT_TRUE(reference.weather.rain.radius.given());
    EXPECT_EQ(reference.fittedTo(generateIsland({.worldSize = 100.0f})).camera.farPlane.value(),
              100.0f);
}

} // namespace
} // namespace terrain::test
