#include "CameraPath.hpp"
#include "Runs.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Scene.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <unistd.h>
#include <vector>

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

std::string jsonEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out;
}

// What --stats says about the terrain: its size, spacing and extent in world units (metres for
// a georeferenced source), height range, hole samples and CRS.
std::string terrainStatsJson(const terrain::Heightfield& f) {
    std::ostringstream out;
    const glm::vec3 lo = f.worldMin();
    const glm::vec3 hi = f.worldMax();
    out << "{\"width\": " << f.width() << ", \"height\": " << f.height() << ", \"spacing\": ["
        << f.spacing().x << ", " << f.spacing().y << "], \"extent\": [" << hi.x - lo.x << ", "
        << hi.z - lo.z << "], \"height_range\": [" << lo.y << ", " << hi.y
        << "], \"hole_samples\": " << f.holeCount()
        << ", \"georeferenced\": " << (f.georeference() ? "true" : "false");
    if (f.georeference() && f.georeference()->gridEpsg != 0) {
        out << ", \"epsg\": " << f.georeference()->gridEpsg;
    }
    out << "}";
    return out.str();
}

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    const std::size_t index =
        std::min(values.size() - 1, std::size_t(p * double(values.size() - 1) + 0.5));
    return values[index];
}

} // namespace

int runHeadless(const DemoOptions& options) {
    const std::filesystem::path screenshot =
        options.screenshot.empty() ? std::filesystem::path("terrain-demo.png") : options.screenshot;
    checkWritable(screenshot);
    const terrain::SceneDesc desc = sceneDescFor(options); // bad config: fail before any GL work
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
        [&scene](float x, float z) { return scene.terrain().heightfield().heightAt(x, z); });
    scene.terrain().setDebugView(options.debugView);
    if (options.camera) {
        camera.setPose({options.camera->x, options.camera->y, options.camera->z},
                       options.camera->yaw, options.camera->pitch);
    }
    if (options.time) {
        scene.setTime(*options.time);
    }

    constexpr float kDt = 1.0f / 60.0f;
    std::vector<double> frameMs;
    for (int frame = 0; frame < options.frames; ++frame) {
        const auto start = std::chrono::steady_clock::now();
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
        frameMs.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    context->readPixels().save(screenshot);
    std::fprintf(stderr, "terrain-demo: wrote %s\n", std::filesystem::absolute(screenshot).c_str());
    if (options.stats) {
        const std::size_t triangles =
            scene.terrain().lastSelection().triangleCount() + scene.water().triangleCount();
        std::printf("{\"frames\": %d, \"median_ms\": %.3f, \"p95_ms\": %.3f, \"backend\": \"%s\", "
                    "\"renderer\": \"%s\", \"width\": %d, \"height\": %d, \"triangles\": %zu, "
                    "\"terrain\": %s}\n",
                    options.frames, percentile(frameMs, 0.5), percentile(frameMs, 0.95),
                    terrain::toString(context->backend()),
                    jsonEscaped(context->rendererName()).c_str(), options.width, options.height,
                    triangles, terrainStatsJson(scene.terrain().heightfield()).c_str());
    }
    return 0;
}

} // namespace demo
