#include "ViewerControls.hpp"

namespace demo {

ViewerControls::ViewerControls(terrain::Scene& scene, terrain::Camera& camera, Actions actions)
    : m_scene(&scene)
    , m_camera(camera)
    , m_actions(std::move(actions)) {}

void ViewerControls::onKey(terrain::Key key, terrain::KeyAction action) {
    using terrain::Key;
    if (action == terrain::KeyAction::Release) {
        return;
    }
    // Held - and + repeat at the key rate, one 0.1 step each.
    if (key == Key::Minus || key == Key::Plus) {
        terrain::GerstnerWaves waves = m_scene->water().waves();
        waves.stepAmplitude(key == Key::Plus ? 1 : -1);
        m_scene->water().setWaves(waves);
        return;
    }
    if (action != terrain::KeyAction::Press) {
        return;
    }
    auto run = [](const std::function<void()>& f) {
        if (f) {
            f();
        }
    };
    switch (key) {
    case Key::Escape:
        run(m_actions.close);
        break;
    case Key::F:
        run(m_actions.toggleFullscreen);
        m_haveCursor = false; // the cursor jumps with the window
        break;
    case Key::L:
        m_scene->setLighting(!m_scene->lighting());
        break;
    case Key::M:
        m_scene->setLightMarker(!m_scene->lightMarker());
        break;
    case Key::N:
        m_scene->weather().setEnabled(!m_scene->weather().enabled());
        break;
    case Key::P:
        run(m_actions.screenshot);
        break;
    case Key::R:
        run(m_actions.reload);
        break;
    case Key::H:
    case Key::F1:
        run(m_actions.help);
        break;
    default:
        break;
    }
}

void ViewerControls::onCursor(double x, double y) {
    if (m_haveCursor) {
        m_camera.processMouseMove(float(x - m_lastX), float(y - m_lastY));
    }
    m_haveCursor = true;
    m_lastX = x;
    m_lastY = y;
}

void ViewerControls::onScroll(double dy) {
    m_camera.processScroll(float(dy));
}

void ViewerControls::applyHeldKeys(const std::function<bool(terrain::Key)>& isDown) {
    using terrain::Key;
    const float forward = (isDown(Key::W) ? 1.0f : 0.0f) - (isDown(Key::S) ? 1.0f : 0.0f);
    const float right = (isDown(Key::D) ? 1.0f : 0.0f) - (isDown(Key::A) ? 1.0f : 0.0f);
    m_camera.setMoveInput(forward, right);
}

} // namespace demo
