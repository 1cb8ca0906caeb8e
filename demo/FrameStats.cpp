#include "FrameStats.hpp"

#include <terrain/EglContext.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>

namespace demo {
namespace {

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
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t index =
        std::min(values.size() - 1, std::size_t(p * double(values.size() - 1) + 0.5));
    return values[index];
}

} // namespace

void FrameStats::frameDone(Clock::time_point start) {
    m_frameMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
}

void FrameStats::gpuTimesIn(const terrain::Scene& scene) {
    const terrain::FrameTimings::Gpu& gpu = scene.lastTimings().gpu;
    if (gpu.valid && (m_gpu.empty() || gpu.frame > m_gpu.back().frame)) {
        m_gpu.push_back(gpu);
    }
}

namespace {

// {"shadow": 1.234, ...}: each pass's median over the recorded frames.
std::string gpuJson(const std::vector<terrain::FrameTimings::Gpu>& frames) {
    using Gpu = terrain::FrameTimings::Gpu;
    static constexpr std::pair<const char*, double Gpu::*> kPasses[] = {
        {"shadow", &Gpu::shadow},   {"reflection", &Gpu::reflection},
        {"terrain", &Gpu::terrain}, {"water", &Gpu::water},
        {"sky", &Gpu::sky},         {"particles", &Gpu::particles},
        {"post", &Gpu::post},       {"total", &Gpu::total}};
    std::string out = "{";
    for (const auto& [name, member] : kPasses) {
        std::vector<double> values;
        for (const Gpu& g : frames) {
            values.push_back(g.*member);
        }
        char entry[64];
        std::snprintf(entry, sizeof entry, "%s\"%s\": %.3f", out.size() > 1 ? ", " : "", name,
                      percentile(values, 0.5));
        out += entry;
    }
    return out + "}";
}

// The streamed terrain's tiles: what was read, evicted and uploaded, what is held, and how often
// a patch drew a coarser tile than its own.
std::string streamingJson(const terrain::TerrainStreamingStats& s) {
    std::ostringstream out;
    out << "{\"samples\": [" << s.width << ", " << s.height << "], \"levels\": " << s.levels
        << ", \"requested\": " << s.cpu.requested << ", \"loaded\": " << s.cpu.loaded
        << ", \"evicted\": " << s.cpu.evicted << ", \"failed\": " << s.cpu.failed
        << ", \"cpu_bytes\": " << s.cpu.residentBytes << ", \"gpu_bytes\": " << s.gpuBytes
        << ", \"gpu_tiles\": " << s.gpuTiles << ", \"uploaded\": " << s.uploaded
        << ", \"gpu_evicted\": " << s.gpuEvicted << ", \"frames\": " << s.frames
        << ", \"coarser_frames\": " << s.coarserFrames
        << ", \"fading_patches\": " << s.fadingPatches << "}";
    return out.str();
}

} // namespace

std::string FrameStats::json(const terrain::GlContext& context, terrain::Scene& scene) {
    scene.collectGpuTimings();
    gpuTimesIn(scene);
    const std::size_t triangles =
        scene.terrain().lastSelection().triangleCount() + scene.water().triangleCount();
    const terrain::Extent size = context.framebufferSize();
    const std::string renderer = jsonEscaped(context.rendererName());
    const std::string terrainJson = terrainStatsJson(scene.terrain().heightfield());
    const terrain::TerrainStreamingStats streaming = scene.terrain().streamingStats();
    // Which EGL device rendered (ContextDesc::eglDevice, TERRAIN_EGL_DEVICE).
    std::string extras;
    if (const auto* egl = dynamic_cast<const terrain::EglContext*>(&context)) {
        extras += ", \"egl_device\": \"" + jsonEscaped(egl->deviceDescription()) + "\"";
    }
    if (!m_gpu.empty()) {
        extras += ", \"gpu_ms\": " + gpuJson(m_gpu);
    }
    if (streaming.enabled) {
        extras += ", \"streaming\": " + streamingJson(streaming);
    }
    if (scene.weather().enabled()) {
        // What the last frame drew of the particles alive: those that could reach the view.
        extras += ", \"weather\": {\"rain_alive\": " +
                  std::to_string(scene.weather().rain().instances().size()) +
                  ", \"rain_drawn\": " + std::to_string(scene.weather().drawnRainDrops()) +
                  ", \"fog_alive\": " + std::to_string(scene.weather().fog().instances().size()) +
                  ", \"fog_drawn\": " + std::to_string(scene.weather().drawnFogPuffs()) + "}";
    }
    auto print = [&](char* buffer, std::size_t capacity) {
        return std::snprintf(buffer, capacity,
                             "{\"frames\": %d, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
                             "\"backend\": \"%s\", \"renderer\": \"%s\", \"width\": %d, "
                             "\"height\": %d, \"triangles\": %zu%s, \"terrain\": %s}",
                             frames(), percentile(m_frameMs, 0.5), percentile(m_frameMs, 0.95),
                             terrain::toString(context.backend()), renderer.c_str(), size.width,
                             size.height, triangles, extras.c_str(), terrainJson.c_str());
    };
    std::string out(std::size_t(print(nullptr, 0)), '\0');
    print(out.data(), out.size() + 1);
    return out;
}

} // namespace demo
