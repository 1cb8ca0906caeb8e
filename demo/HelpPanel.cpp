#include "HelpPanel.hpp"

#include "DemoOptions.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace demo {

HelpPanel::HelpPanel(terrain::GlfwContext& window) {
    window.makeCurrent();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window.nativeWindow()), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

HelpPanel::~HelpPanel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void HelpPanel::draw(terrain::Scene& scene, const terrain::Camera& camera, float frameSeconds) {
    if (!m_visible) {
        return;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::Begin("libterrain (H or F1 to hide)");
    ImGui::Text("%.1f ms per frame", double(frameSeconds) * 1000.0);
    const glm::vec3 p = camera.position();
    ImGui::Text("camera (%.2f, %.2f, %.2f) yaw %.1f pitch %.1f fov %.1f", double(p.x), double(p.y),
                double(p.z), double(camera.yaw()), double(camera.pitch()), double(camera.fov()));
    bool lighting = scene.lighting();
    if (ImGui::Checkbox("lighting (L)", &lighting)) {
        scene.setLighting(lighting);
    }
    bool weather = scene.weather().enabled();
    if (ImGui::Checkbox("weather (N)", &weather)) {
        scene.weather().setEnabled(weather);
    }
    bool marker = scene.lightMarker();
    if (ImGui::Checkbox("light cube (M)", &marker)) {
        scene.setLightMarker(marker);
    }
    bool wireframe = scene.wireframe();
    if (ImGui::Checkbox("wireframe", &wireframe)) {
        scene.setWireframe(wireframe);
    }
    terrain::GerstnerWaves waves = scene.water().waves();
    if (!waves.waves.empty()) {
        float amplitude = waves.waves[0].amplitude;
        if (ImGui::SliderFloat("wave height (- +)", &amplitude, 0.0f, 2.0f)) {
            for (terrain::GerstnerWave& w : waves.waves) {
                w.amplitude = amplitude;
            }
            scene.water().setWaves(waves);
        }
    }
    if (ImGui::CollapsingHeader("keys and flags")) {
        ImGui::TextUnformatted(demoUsage().c_str());
    }
    ImGui::End();
    ImGui::Render();
    // ImGui's colours are sRGB already; Scene::render leaves GL_FRAMEBUFFER_SRGB off after its
    // frame, so they are drawn as they are.
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

} // namespace demo
