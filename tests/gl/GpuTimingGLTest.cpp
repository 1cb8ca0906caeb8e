// Scene::setGpuTimingEnabled: per-pass GPU times from timer queries, read without waiting.
#include "support/GlTest.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Scene.hpp>

namespace terrain::test {
namespace {

class GpuTimingGLTest : public GlTest {};

TEST_F(GpuTimingGLTest, EveryPassGetsItsGpuTimeWithoutWaiting) {
    SceneDesc desc;
    desc.weather.enabled = true;
    Scene scene(*context, desc);
    const Camera camera(desc.cameraDesc());
    ASSERT_TRUE(scene.setGpuTimingEnabled(true)) << "Mesa has GL_TIME_ELAPSED queries (GL 3.3)";
    scene.render(camera);
    // A render never waits for its own queries: the first frame's figures are at best in by the
    // time the next one reads them.
    const FrameTimings::Gpu afterOne = scene.lastTimings().gpu;
    EXPECT_TRUE(!afterOne.valid || afterOne.frame == 1);
    for (int i = 0; i < 3; ++i) {
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        EXPECT_LE(scene.lastTimings().gpu.frame, std::uint64_t(i + 2));
    }
    scene.collectGpuTimings();
    const FrameTimings::Gpu gpu = scene.lastTimings().gpu;
    ASSERT_TRUE(gpu.valid);
    EXPECT_EQ(gpu.frame, 4u) << "after waiting, the newest frame's";
    EXPECT_GT(gpu.terrain, 0.0);
    EXPECT_GT(gpu.water, 0.0);
    EXPECT_GT(gpu.reflection, 0.0);
    EXPECT_GT(gpu.post, 0.0);
    EXPECT_GE(gpu.shadow, 0.0);
    EXPECT_GE(gpu.particles, 0.0);
    EXPECT_NEAR(gpu.total,
                gpu.shadow + gpu.reflection + gpu.terrain + gpu.water + gpu.sky + gpu.particles +
                    gpu.post,
                1e-9);
    // The CPU-side timings are untouched (glFinish timing is off).
    EXPECT_EQ(scene.lastTimings().total, 0.0);
}

TEST_F(GpuTimingGLTest, BothTimingsTogetherAndOffAgain) {
    SceneDesc desc;
    Scene scene(*context, desc);
    const Camera camera(desc.cameraDesc());
    scene.setTimingEnabled(true);
    ASSERT_TRUE(scene.setGpuTimingEnabled(true));
    scene.render(camera);
    scene.render(camera);
    scene.collectGpuTimings();
    const FrameTimings& t = scene.lastTimings();
    EXPECT_GT(t.total, 0.0);
    EXPECT_TRUE(t.gpu.valid);
    EXPECT_GT(t.gpu.terrain, 0.0);
    // The GPU's terrain time fits within the fenced wall time of the pass, give or take the
    // driver's clock granularity.
    EXPECT_LT(t.gpu.terrain, t.terrain * 1.5 + 5.0);
    EXPECT_TRUE(scene.setGpuTimingEnabled(false));
    scene.render(camera);
    scene.collectGpuTimings(); // nothing outstanding: no effect, no GL error
}

} // namespace
} // namespace terrain::test
