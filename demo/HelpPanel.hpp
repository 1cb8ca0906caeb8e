#pragma once

#include <terrain/Camera.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/Scene.hpp>

#include <memory>

namespace demo {

// The viewer's help overlay and live-parameter panel (Dear ImGui), toggled by H or F1: the keys,
// the toggles, wave height and fog, the camera pose and the frame time.
class HelpPanel {
public:
    // Attaches to the window (ImGui's GLFW back-end chains the window's own input callbacks).
    explicit HelpPanel(terrain::GlfwContext& window);
    ~HelpPanel();
    HelpPanel(const HelpPanel&) = delete;
    HelpPanel& operator=(const HelpPanel&) = delete;

    void setVisible(bool on) { m_visible = on; }
    bool visible() const { return m_visible; }
    // Draws the panel over the window's current frame (nothing while hidden).
    void draw(terrain::Scene& scene, const terrain::Camera& camera, float frameSeconds);

private:
    bool m_visible = false;
};

} // namespace demo
