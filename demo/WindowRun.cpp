#include "CameraPath.hpp"
#include "FrameStats.hpp"
#include "Runs.hpp"
#include "ViewerControls.hpp"

#ifdef TERRAIN_DEMO_HAVE_IMGUI
#include "HelpPanel.hpp"
#endif

#include <terrain/Error.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/Scene.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>

namespace demo {

int runWindow(const DemoOptions& options) {
    // A bad config fails before a window opens.
    terrain::SceneDesc desc = sceneDescFor(options.scene);
    terrain::ContextDesc contextDesc;
    contextDesc.width = options.width;
    contextDesc.height = options.height;
    contextDesc.title = "libterrain";
    terrain::GlfwContext window(contextDesc);
    auto scene = std::make_unique<terrain::Scene>(window, desc);
    terrain::Camera camera(scene->desc().cameraDesc());
    // camera.collision keeps the eye above the terrain (and the water, from cameraDesc()).
    camera.setGroundHeightQuery(
        [&scene](float x, float z) { return scene->terrain().heightAt(x, z); });
    scene->terrain().setDebugView(options.debugView);
    if (options.camera) {
        camera.setPose({options.camera->x, options.camera->y, options.camera->z},
                       options.camera->yaw, options.camera->pitch);
    }
    if (options.time) {
        scene->setTime(*options.time);
    }
    CameraPath recorded;

    std::unique_ptr<ViewerControls> controls; // made below; reload needs to reach it
    ViewerControls::Actions actions;
    actions.close = [&] { window.requestClose(); };
    actions.toggleFullscreen = [&] { window.toggleFullscreen(); };
    actions.screenshot = [&] {
        const std::string name = "terrain-demo-" + std::to_string(std::time(nullptr)) + ".png";
        try {
            window.readPixels().save(name);
            std::fprintf(stderr, "terrain-demo: wrote %s\n", name.c_str());
        } catch (const terrain::Error& error) {
            std::fprintf(stderr, "terrain-demo: %s\n", error.what());
        }
    };
    actions.reload = [&] {
        // A broken edit of the config keeps the running scene and says why.
        try {
            terrain::SceneDesc next = sceneDescFor(options.scene);
            auto replacement = std::make_unique<terrain::Scene>(window, next);
            replacement->setTime(scene->time());
            scene = std::move(replacement);
            controls->setScene(*scene);
            std::fprintf(stderr, "terrain-demo: configuration reloaded\n");
        } catch (const terrain::Error& error) {
            std::fprintf(stderr, "terrain-demo: reload failed, keeping the scene: %s\n",
                         error.what());
        }
    };
#ifdef TERRAIN_DEMO_HAVE_IMGUI
    HelpPanel panel(window);
    actions.help = [&] { panel.setVisible(!panel.visible()); };
#else
    actions.help = [] { std::fputs(demoUsage().c_str(), stderr); };
#endif
    controls = std::make_unique<ViewerControls>(*scene, camera, actions);

    window.setCursorCaptured(true);
    window.onCursor = [&](double x, double y) { controls->onCursor(x, y); };
    window.onScroll = [&](double dy) { controls->onScroll(dy); };
    window.onKey = [&](terrain::Key key, terrain::KeyAction action) {
        controls->onKey(key, action);
    };

    // --frames N closes the window after N frames, so that --stats times the window path. Frame
    // times are kept only for --stats: an interactive session may run for hours.
    FrameStats stats;
    if (options.stats) {
        scene->setGpuTimingEnabled(true); // timer queries; no wait added to the frames
    }
    int frames = 0;
    auto last = FrameStats::Clock::now();
    while (!window.shouldClose() && !(options.frames && frames >= *options.frames)) {
        const auto now = FrameStats::Clock::now();
        const float dt = std::chrono::duration<float>(now - last).count();
        last = now;
        controls->applyHeldKeys([&](terrain::Key key) { return window.isKeyDown(key); });
        camera.update(dt);
        scene->update(camera, dt);
        scene->render(camera);
#ifdef TERRAIN_DEMO_HAVE_IMGUI
        panel.draw(*scene, camera, dt);
#endif
        window.swapBuffers();
        window.pollEvents();
        if (!options.record.empty()) {
            const glm::vec3 p = camera.position();
            recorded.add({scene->time(), p.x, p.y, p.z, camera.yaw(), camera.pitch()});
        }
        ++frames;
        if (options.stats) {
            stats.frameDone(now);
            stats.gpuTimesIn(*scene);
        }
    }
    if (!options.record.empty()) {
        recorded.save(options.record);
        std::fprintf(stderr, "terrain-demo: recorded %zu camera keys to %s\n",
                     recorded.keys().size(), options.record.string().c_str());
    }
    if (options.stats) {
        std::printf("%s\n", stats.json(window, *scene).c_str());
    }
    return 0;
}

} // namespace demo
