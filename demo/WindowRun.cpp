#include "CameraPath.hpp"
#include "Runs.hpp"

#include <terrain/Error.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/Scene.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>

namespace demo {

int runWindow(const DemoOptions& options) {
    terrain::SceneDesc desc = sceneDescFor(options); // bad config: fail before opening a window
    terrain::ContextDesc contextDesc;
    contextDesc.width = options.width;
    contextDesc.height = options.height;
    contextDesc.title = "libterrain";
    terrain::GlfwContext window(contextDesc);
    auto scene = std::make_unique<terrain::Scene>(window, desc);
    terrain::Camera camera(desc.cameraDesc());
    if (options.camera) {
        camera.setPose({options.camera->x, options.camera->y, options.camera->z},
                       options.camera->yaw, options.camera->pitch);
    }
    if (options.time) {
        scene->setTime(*options.time);
    }
    CameraPath recorded;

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
        if (action == terrain::KeyAction::Release) {
            return;
        }
        // Held - and + repeat, like the reference's per-frame key polling but at the key rate.
        if (key == terrain::Key::Minus || key == terrain::Key::Plus) {
            scene->water().stepWaveAmplitude(key == terrain::Key::Plus ? 1 : -1);
            return;
        }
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
            scene->setLighting(!scene->lighting());
            break;
        case terrain::Key::M:
            scene->setLightMarker(!scene->lightMarker());
            break;
        case terrain::Key::N:
            scene->weather().setEnabled(!scene->weather().enabled());
            break;
        case terrain::Key::P: {
            const std::string name = "terrain-demo-" + std::to_string(std::time(nullptr)) + ".png";
            try {
                window.readPixels().save(name);
                std::fprintf(stderr, "terrain-demo: wrote %s\n", name.c_str());
            } catch (const terrain::Error& error) {
                std::fprintf(stderr, "terrain-demo: %s\n", error.what());
            }
            break;
        }
        case terrain::Key::R:
            // A broken edit of the config keeps the running scene and says why.
            try {
                desc = sceneDescFor(options);
                const double time = scene->time();
                scene.reset();
                scene = std::make_unique<terrain::Scene>(window, desc);
                scene->setTime(time);
                std::fprintf(stderr, "terrain-demo: configuration reloaded\n");
            } catch (const terrain::Error& error) {
                std::fprintf(stderr, "terrain-demo: reload failed, keeping the scene: %s\n",
                             error.what());
                if (!scene) {
                    scene = std::make_unique<terrain::Scene>(window, terrain::SceneDesc());
                }
            }
            break;
        case terrain::Key::H:
        case terrain::Key::F1:
            std::fputs(demoUsage().c_str(), stderr);
            break;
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
        scene->update(camera, dt);
        scene->render(camera);
        window.swapBuffers();
        window.pollEvents();
        if (!options.record.empty()) {
            const glm::vec3 p = camera.position();
            recorded.add({scene->time(), p.x, p.y, p.z, camera.yaw(), camera.pitch()});
        }
    }
    if (!options.record.empty()) {
        recorded.save(options.record);
        std::fprintf(stderr, "terrain-demo: recorded %zu camera keys to %s\n",
                     recorded.keys().size(), options.record.string().c_str());
    }
    return 0;
}

} // namespace demo
