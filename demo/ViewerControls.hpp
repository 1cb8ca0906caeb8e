#pragma once

#include <terrain/Camera.hpp>
#include <terrain/Key.hpp>
#include <terrain/Scene.hpp>

#include <functional>

namespace demo {

// The viewer's input layer: the reference's keys (W A S D, mouse look, scroll zoom, - and +
// waves, N weather, L lighting, M light cube, F fullscreen, Escape) plus P screenshot, R reload
// and H/F1 help, mapped onto a Scene and a Camera. Window-system free, so tests drive it directly.
class ViewerControls {
public:
    struct Actions {
        std::function<void()> toggleFullscreen{};
        std::function<void()> close{};
        std::function<void()> screenshot{};
        std::function<void()> reload{};
        std::function<void()> help{};
    };

    ViewerControls(terrain::Scene& scene, terrain::Camera& camera, Actions actions);

    // The scene may be replaced (R reloads the configuration into a new Scene).
    void setScene(terrain::Scene& scene) { m_scene = &scene; }
    void onKey(terrain::Key key, terrain::KeyAction action);
    void onCursor(double x, double y);
    void onScroll(double dy);
    // Forgets the last cursor position (after the window jumped, e.g. fullscreen).
    void resetCursor() { m_haveCursor = false; }
    // Movement from the keys held now (isDown answers for W, A, S, D).
    void applyHeldKeys(const std::function<bool(terrain::Key)>& isDown);

private:
    terrain::Scene* m_scene;
    terrain::Camera& m_camera;
    Actions m_actions;
    bool m_haveCursor = false;
    double m_lastX = 0.0;
    double m_lastY = 0.0;
};

} // namespace demo
