#include "Runs.hpp"

#include <terrain/GlfwContext.hpp>
#include <terrain/Scene.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>

namespace demo {

int runWindow(const DemoOptions& options) {
    terrain::ContextDesc contextDesc;
    contextDesc.width = options.width;
    contextDesc.height = options.height;
    contextDesc.title = "libterrain";
    terrain::GlfwContext window(contextDesc);
    terrain::SceneDesc desc;
    terrain::Scene scene(window, desc);
    terrain::Camera camera(desc.camera);
    if (options.camera) {
        camera.setPose({options.camera->x, options.camera->y, options.camera->z},
                       options.camera->yaw, options.camera->pitch);
    }
    if (options.time) {
        scene.setTime(*options.time);
    }

    bool haveCursor = false;
    double lastX = 0.0;
    double lastY = 0.0;
    window.setCursorCaptured(true);
    window.onCursor = [&](double x, double y) {
        if (haveCursor) {
            camera.processMouseMove(float(x - lastX), float(y - lastY));
        }
        haveCursor = true;
        lastX = x;
        lastY = y;
    };
    window.onScroll = [&](double dy) { camera.processScroll(float(dy)); };
    window.onKey = [&](terrain::Key key, terrain::KeyAction action) {
        if (action != terrain::KeyAction::Press) {
            return;
        }
        switch (key) {
        case terrain::Key::Escape:
            window.requestClose();
            break;
        case terrain::Key::F:
            window.toggleFullscreen();
            haveCursor = false; // the cursor jumps with the window
            break;
        case terrain::Key::L:
            scene.setLighting(!scene.lighting());
            break;
        case terrain::Key::M:
            scene.setLightMarker(!scene.lightMarker());
            break;
        case terrain::Key::P: {
            const std::string name = "terrain-demo-" + std::to_string(std::time(nullptr)) + ".png";
            window.readPixels().save(name);
            std::fprintf(stderr, "terrain-demo: wrote %s\n", name.c_str());
            break;
        }
        default:
            break;
        }
    };

    auto last = std::chrono::steady_clock::now();
    while (!window.shouldClose()) {
        const auto now = std::chrono::steady_clock::now();
        const float dt = std::chrono::duration<float>(now - last).count();
        last = now;
        const float forward = (window.isKeyDown(terrain::Key::W) ? 1.0f : 0.0f) -
                              (window.isKeyDown(terrain::Key::S) ? 1.0f : 0.0f);
        const float right = (window.isKeyDown(terrain::Key::D) ? 1.0f : 0.0f) -
                            (window.isKeyDown(terrain::Key::A) ? 1.0f : 0.0f);
        camera.setMoveInput(forward, right);
        camera.update(dt);
        scene.update(camera, dt);
        scene.render(camera);
        window.swapBuffers();
        window.pollEvents();
    }
    return 0;
}

} // namespace demo
