#include "CameraPath.hpp"
#include "FrameStats.hpp"
#include "Runs.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Scene.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <unistd.h>

namespace demo {
namespace {

// Refuses an unusable screenshot path before any rendering, so a bad path costs nothing.
void checkWritable(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw terrain::Error("--screenshot: '" + path.string() + "' is a directory");
    }
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    if (!std::filesystem::is_directory(folder, ec)) {
        throw terrain::Error("--screenshot: folder '" + folder.string() + "' does not exist");
    }
    if (::access(folder.c_str(), W_OK) != 0) {
        throw terrain::Error("--screenshot: folder '" + folder.string() + "' is not writable");
    }
}

// Frames a streamed terrain's screenshot waits at most for its tiles (each frame uploads up to
// terrain.streaming.uploadsPerFrame of them).
constexpr int kMaxConvergeFrames = 400;

} // namespace

int runHeadless(const DemoOptions& options) {
    const std::filesystem::path screenshot =
        options.screenshot.empty() ? std::filesystem::path("terrain-demo.png") : options.screenshot;
    checkWritable(screenshot);
    // A bad config fails before any GL work.
    const terrain::SceneDesc desc = sceneDescFor(options.scene);
    std::optional<CameraPath> path;
    if (!options.path.empty()) {
        path = CameraPath::load(options.path);
    }

    terrain::ContextDesc contextDesc;
    contextDesc.width = options.width;
    contextDesc.height = options.height;
    std::unique_ptr<terrain::GlContext> context =
        options.backend ? terrain::createContext(*options.backend, contextDesc)
                        : terrain::createHeadlessContext(contextDesc);
    terrain::Scene scene(*context, desc);
    // The scene's desc is fitted to the terrain: a DEM's camera frames it, at its scale.
    terrain::Camera camera(scene.desc().cameraDesc());
    // camera.collision keeps the eye above the terrain (and the water, from cameraDesc()).
    camera.setGroundHeightQuery(
        [&scene](float x, float z) { return scene.terrain().heightAt(x, z); });
    scene.terrain().setDebugView(options.debugView);
    if (options.camera) {
        camera.setPose({options.camera->x, options.camera->y, options.camera->z},
                       options.camera->yaw, options.camera->pitch);
    }
    if (options.time) {
        scene.setTime(*options.time);
    }

    constexpr float kDt = 1.0f / 60.0f;
    const int frames = options.frames.value_or(1);
    FrameStats stats;
    if (options.stats) {
        scene.setGpuTimingEnabled(true); // timer queries; no wait added to the frames
    }
    for (int frame = 0; frame < frames; ++frame) {
        const auto start = FrameStats::Clock::now();
        if (frame > 0) {
            camera.update(kDt);
            scene.update(camera, kDt);
        }
        if (path) {
            path->apply(scene.time(), camera);
        }
        scene.render(camera);
        context->swapBuffers();
        context->finish();
        stats.frameDone(start);
        stats.gpuTimesIn(scene);
    }
    // A streamed terrain draws its resident levels until the tiles it asked for arrive (and
    // then fades them in over terrain.streaming.fadeFrames): the screenshot waits for that, so
    // it is the frame a static render of the pose converges to (these frames are not in the
    // stats; the scene's time stands still).
    terrain::Terrain& ground = scene.terrain();
    auto converged = [&ground] {
        const terrain::TerrainStreamingStats s = ground.streamingStats();
        return s.coarserPatches == 0 && s.fadingPatches == 0;
    };
    for (int more = 0; ground.streamed() && more < kMaxConvergeFrames && !converged(); ++more) {
        ground.waitForStreamedTiles();
        scene.render(camera);
        context->finish();
    }
    context->readPixels().save(screenshot);
    std::fprintf(stderr, "terrain-demo: wrote %s\n", std::filesystem::absolute(screenshot).c_str());
    if (options.stats) {
        std::printf("%s\n", stats.json(*context, scene).c_str());
    }
    return 0;
}

} // namespace demo
