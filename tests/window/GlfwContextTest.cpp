// Runs under xvfb-run (ctest label gl-glfw): a real window on a virtual X display.
#include "gl/Gl.hpp"

#include <terrain/Error.hpp>
#include <terrain/GlfwContext.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace terrain {
namespace {

// Window managers apply size changes asynchronously; poll until the size settles.
Extent waitForSize(GlfwContext& window, Extent wanted) {
    Extent size = window.framebufferSize();
    for (int i = 0; i < 100 && !(size == wanted); ++i) {
        window.pollEvents();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        size = window.framebufferSize();
    }
    return size;
}

void clearTo(GlfwContext& window, float r, float g, float b) {
    const Extent size = window.framebufferSize();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.width, size.height);
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

TEST(GlfwContextTest, RendersIntoAWindow) {
    GlfwContext window({.width = 320, .height = 240, .title = "libterrain test"});
    window.makeCurrent();
    EXPECT_EQ(window.backend(), Backend::Glfw);
    EXPECT_EQ(waitForSize(window, {320, 240}), (Extent{320, 240}));
    clearTo(window, 0.0f, 1.0f, 0.0f);
    const Image frame = window.readPixels();
    ASSERT_EQ(frame.width(), 320);
    EXPECT_EQ(frame.u8()[1], 255);
    window.swapBuffers();
}

TEST(GlfwContextTest, FullscreenRoundTripRestoresTheWindow) {
    GlfwContext window({.width = 320, .height = 240});
    window.makeCurrent();
    waitForSize(window, {320, 240});
    window.toggleFullscreen();
    EXPECT_TRUE(window.isFullscreen());
    // xvfb-run's screen is 1280x1024 (tests/CMakeLists.txt).
    EXPECT_EQ(waitForSize(window, {1280, 1024}), (Extent{1280, 1024}));
    clearTo(window, 1.0f, 0.0f, 0.0f);
    EXPECT_EQ(window.readPixels().width(), 1280);
    window.toggleFullscreen();
    EXPECT_FALSE(window.isFullscreen());
    EXPECT_EQ(waitForSize(window, {320, 240}), (Extent{320, 240}));
    clearTo(window, 0.0f, 0.0f, 1.0f);
    const Image frame = window.readPixels();
    ASSERT_EQ(frame.width(), 320);
    EXPECT_EQ(frame.u8()[2], 255) << "the frame is still correct after the round trip";
}

TEST(GlfwContextTest, ResizeCallbackReportsTheNewSize) {
    GlfwContext window({.width = 200, .height = 100});
    Extent reported;
    window.onFramebufferResize = [&](Extent size) { reported = size; };
    window.resize({300, 150});
    waitForSize(window, {300, 150});
    for (int i = 0; i < 50 && !(reported == Extent{300, 150}); ++i) {
        window.pollEvents(); // the size can be queried before its event is delivered
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(reported, (Extent{300, 150}));
}

} // namespace
} // namespace terrain
