// The viewer's help overlay (Dear ImGui) on a real window under Xvfb.
#include "HelpPanel.hpp"
#include "ViewerControls.hpp"

#include "support/GoldenImage.hpp"

#include <gtest/gtest.h>

namespace terrain {
namespace {

TEST(HelpPanelTest, HOrF1TogglesAPanelDrawnOverTheFrame) {
    GlfwContext window({.width = 320, .height = 240});
    Scene scene(window, {});
    Camera camera(SceneDesc().cameraDesc());
    demo::HelpPanel panel(window);
    demo::ViewerControls controls(scene, camera,
                                  {.help = [&] { panel.setVisible(!panel.visible()); }});
    auto frame = [&] {
        scene.render(camera);
        panel.draw(scene, camera, 1.0f / 60.0f);
        return window.readPixels();
    };
    const Image hidden = frame();
    controls.onKey(Key::H, KeyAction::Press);
    EXPECT_TRUE(panel.visible());
    frame(); // ImGui lays a new window out on its first frame
    const Image shown = frame();
    EXPECT_GT(test::compareImages(hidden, shown, 8).outlierFraction, 0.02) << "the panel shows";
    test::writeTestOutput(shown, "help_panel.png");
    controls.onKey(Key::F1, KeyAction::Press);
    EXPECT_FALSE(panel.visible());
    EXPECT_LE(test::compareImages(hidden, frame(), 8).outlierFraction, 0.001) << "and hides again";
}

} // namespace
} // namespace terrain
