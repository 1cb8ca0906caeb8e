// The viewer's keys through its input layer, on a real window under Xvfb.
#include "ViewerControls.hpp"

#include "support/GoldenImage.hpp"

#include <terrain/GlfwContext.hpp>
#include <terrain/Scene.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace terrain {
namespace {

Extent settle(GlfwContext& window, Extent wanted) {
    Extent size = window.framebufferSize();
    for (int i = 0; i < 100 && !(size == wanted); ++i) {
        window.pollEvents();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        size = window.framebufferSize();
    }
    return size;
}

TEST(ViewerControlsTest, ReferenceKeysDriveTheScene) {
    GlfwContext window({.width = 320, .height = 240});
    Scene scene(window, {});
    Camera camera(SceneDesc().cameraDesc());
    int closes = 0;
    demo::ViewerControls controls(
        scene, camera,
        {.toggleFullscreen = [&] { window.toggleFullscreen(); }, .close = [&] { ++closes; }});
    const auto press = [&](Key key) { controls.onKey(key, KeyAction::Press); };

    press(Key::N);
    EXPECT_TRUE(scene.weather().enabled());
    press(Key::N);
    EXPECT_FALSE(scene.weather().enabled());
    press(Key::L);
    EXPECT_FALSE(scene.lighting());
    press(Key::L);
    press(Key::M);
    EXPECT_TRUE(scene.lightMarker());
    press(Key::Plus);
    controls.onKey(Key::Plus, KeyAction::Repeat);
    EXPECT_NEAR(scene.water().waves().waves[0].amplitude, 0.2f, 1e-6f);
    for (int i = 0; i < 5; ++i) {
        press(Key::Minus);
    }
    EXPECT_EQ(scene.water().waves().waves[0].amplitude, 0.0f) << "never below 0";
    press(Key::Escape);
    EXPECT_EQ(closes, 1);

    const float fov = camera.fov();
    controls.onScroll(3.0);
    EXPECT_LT(camera.fov(), fov);
    const float yaw = camera.yaw();
    controls.onCursor(100, 100);
    controls.onCursor(150, 100);
    EXPECT_NEAR(camera.yaw(), yaw + 5.0f, 1e-3f); // 50 px at 0.1 deg/px
    controls.applyHeldKeys([](Key key) { return key == Key::W; });
    camera.update(0.5f);
    EXPECT_GT(camera.speed(), 0.0f);
}

TEST(ViewerControlsTest, FrameIsStillCorrectAfterAFullscreenRoundTrip) {
    GlfwContext window({.width = 320, .height = 240});
    window.makeCurrent();
    settle(window, {320, 240});
    Scene scene(window, {});
    Camera camera(SceneDesc().cameraDesc());
    demo::ViewerControls controls(scene, camera,
                                  {.toggleFullscreen = [&] { window.toggleFullscreen(); }});
    scene.render(camera);
    const Image before = window.readPixels();

    controls.onKey(Key::F, KeyAction::Press);
    EXPECT_TRUE(window.isFullscreen());
    EXPECT_EQ(settle(window, {1280, 1024}), (Extent{1280, 1024}));
    scene.render(camera);
    EXPECT_EQ(window.readPixels().width(), 1280);
    controls.onKey(Key::F, KeyAction::Press);
    EXPECT_FALSE(window.isFullscreen());
    EXPECT_EQ(settle(window, {320, 240}), (Extent{320, 240}));
    scene.render(camera);
    const Image after = window.readPixels();
    ASSERT_EQ(after.width(), 320);
    const test::ImageDifference d = test::compareImages(before, after, 8);
    EXPECT_LE(d.meanDifference, 0.5) << "off-screen passes must survive the round trip";
}

} // namespace
} // namespace terrain
