// Resource lifetime and isolation: a Scene frees every GL object it made, however often it is
// recreated; two Scenes on two contexts do not share hidden state. The soak test (ctest label
// `soak`, its own entry) renders for a long time and checks memory and GL objects stay flat.
#include "support/AllocationCounter.hpp"
#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"
#include "support/MemoryGrowth.hpp"

#include <terrain/GlObjectCount.hpp>
#include <terrain/Scene.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace terrain::test {
namespace {

// Every feature that owns GL objects or per-frame state: shadows, reflection, waves, weather.
SceneDesc everyFeature() {
    SceneDesc desc;
    desc.shadow.enabled = true;
    desc.shadow.resolution = 256;
    desc.reflection.enabled = true;
    desc.weather.enabled = true;
    desc.water.waves = GerstnerWaves::referencePreset(0.2f);
    return desc;
}

Image renderFrames(GlContext& context, Scene& scene, Camera& camera, int frames) {
    for (int i = 0; i < frames; ++i) {
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
    }
    return context.readPixels();
}

class LifetimeGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 64;
        height = 48;
        GlTest::SetUp();
    }
};

TEST_F(LifetimeGLTest, RecreatingASceneAHundredTimesLeavesNoGlObject) {
    const std::int64_t before = liveGlObjectCount();
    std::int64_t whileAlive = -1;
    for (int i = 0; i < 100; ++i) {
        Scene scene(*context, everyFeature());
        Camera camera(scene.desc().cameraDesc());
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        const std::int64_t live = liveGlObjectCount();
        ASSERT_GT(live, before) << "the scene made no GL object: the count cannot prove anything";
        if (whileAlive < 0) {
            whileAlive = live;
        }
        // Each incarnation owns the same objects: a growing count would be a leak per frame or
        // per scene even before the scene is destroyed.
        ASSERT_EQ(live, whileAlive) << "at recreation " << i;
    }
    EXPECT_EQ(liveGlObjectCount(), before);
}

TEST_F(LifetimeGLTest, TwoScenesOnTwoContextsRenderAsIfAlone) {
    SceneDesc calm;
    SceneDesc stormy = everyFeature();
    stormy.weather.rain.seed = 7;
    // Each scene alone on a fresh context: what it must look like when interleaved.
    auto alone = [&](const SceneDesc& desc, int w, int h) {
        auto ctx = makeContext(w, h);
        Scene scene(*ctx, desc);
        Camera camera(desc.cameraDesc());
        return renderFrames(*ctx, scene, camera, 3);
    };
    const Image calmAlone = alone(calm, 64, 48);
    const Image stormyAlone = alone(stormy, 80, 60);

    auto first = makeContext(64, 48);
    auto second = makeContext(80, 60);
    Scene a(*first, calm);
    Scene b(*second, stormy);
    Camera cameraA(calm.cameraDesc());
    Camera cameraB(stormy.cameraDesc());
    Image calmTogether;
    Image stormyTogether;
    // Interleaved frame by frame, so any state one scene leaves bound would show in the other.
    for (int i = 0; i < 3; ++i) {
        calmTogether = renderFrames(*first, a, cameraA, 1);
        stormyTogether = renderFrames(*second, b, cameraB, 1);
    }
    ASSERT_EQ(stormyTogether.width(), 80);
    // Exactly equal: the same driver renders the same frame bit for bit.
    const ImageDifference dA = compareImages(calmTogether, calmAlone, 0);
    const ImageDifference dB = compareImages(stormyTogether, stormyAlone, 0);
    EXPECT_EQ(dA.maxDifference, 0) << writeTestOutput(calmTogether, "two_scenes_calm.png");
    EXPECT_EQ(dB.maxDifference, 0) << writeTestOutput(stormyTogether, "two_scenes_stormy.png");
    // The two descs must give different pictures, or the comparison above proves nothing.
    auto sameSize = makeContext(64, 48);
    Scene c(*sameSize, stormy);
    Camera cameraC(stormy.cameraDesc());
    const Image stormySmall = renderFrames(*sameSize, c, cameraC, 3);
    EXPECT_GT(compareImages(stormySmall, calmAlone, 0).meanDifference, 1.0);
}

// Not part of the quick gl-* runs: ctest's soak-<backend> entries select it by name. Memory is
// judged by its growth rate (support/MemoryGrowth.hpp), sampled every 1000 frames, not by a
// first-to-last difference that one driver step can fail: the bytes of live C++ allocations
// (support/AllocationCounter.hpp: the library's and the test's, not the driver's heap, which
// moves with the machine's load) held to a tenth of a small object a frame, the resident set to
// a coarse bound. TERRAIN_SOAK_LEAK_BYTES=N leaks N bytes a frame on purpose, to see the test
// catch it.
TEST_F(LifetimeGLTest, SoakTenThousandFramesKeepMemoryAndObjectsFlat) {
    ASSERT_TRUE(allocationCounterActive()) << "the soak needs the counting operator new";
    Scene scene(*context, everyFeature());
    Camera camera(scene.desc().cameraDesc());
    const char* leakText = std::getenv("TERRAIN_SOAK_LEAK_BYTES");
    const std::size_t leak = leakText != nullptr ? std::size_t(std::atoll(leakText)) : 0;
    std::vector<std::unique_ptr<char[]>> leaked;
    leaked.reserve(leak > 0 ? 20000 : 0); // the vector's own growth is not the leak measured
    // Warm-up: particle pools fill, driver caches and the allocator settle.
    renderFrames(*context, scene, camera, 500);
    const std::int64_t objectsAfterWarmUp = liveGlObjectCount();
    constexpr int kFrames = 10000;
    constexpr int kEvery = 1000;
    std::vector<long long> allocated;
    std::vector<long long> resident;
    // Interval 0 gives the baseline; intervals 1..10 are the 10000 frames judged.
    for (int frame = -kEvery; frame < kFrames; ++frame) {
        // A slow turn keeps the LOD selection, shadow cache and reflection changing.
        camera.setPose(camera.position(), camera.yaw() + 0.05f, camera.pitch());
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        if (leak > 0 && frame >= 0) {
            leaked.push_back(std::make_unique<char[]>(leak));
        }
        if ((frame + kEvery) % kEvery == kEvery - 1) {
            context->finish(); // nothing in flight: the driver's queued frames hold memory too
            ASSERT_EQ(liveGlObjectCount(), objectsAfterWarmUp) << "at frame " << frame;
            allocated.push_back(liveAllocatedBytes());
            resident.push_back(residentBytes());
        }
    }
    const double allocatedRate = medianGrowthBytesPerFrame(allocated, kEvery);
    const double residentRate = medianGrowthBytesPerFrame(resident, kEvery);
    RecordProperty("allocated_growth_bytes_per_frame", std::to_string(allocatedRate));
    RecordProperty("rss_growth_bytes_per_frame", std::to_string(residentRate));
    std::printf("allocated: %lld bytes after warm-up, %+lld after %d frames; median growth "
                "%.2f bytes/frame (bound %.1f)\n",
                allocated.front(), allocated.back() - allocated.front(), kFrames, allocatedRate,
                kSoakGrowthBoundBytesPerFrame);
    std::printf("resident: %lld bytes after warm-up, %+lld after %d frames; median growth "
                "%.2f bytes/frame (bound %.0f)\n",
                resident.front(), resident.back() - resident.front(), kFrames, residentRate,
                kSoakResidentBoundBytesPerFrame);
    EXPECT_LE(allocatedRate, kSoakGrowthBoundBytesPerFrame)
        << "live allocations grow by " << allocatedRate << " bytes a frame";
    EXPECT_LE(residentRate, kSoakResidentBoundBytesPerFrame)
        << "resident memory grows by " << residentRate << " bytes a frame";
    EXPECT_EQ(liveGlObjectCount(), objectsAfterWarmUp);
}

} // namespace
} // namespace terrain::test
