#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/Scene.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace demo {

// The frame times of a run and the --stats line about it, the same for a window and headless.
class FrameStats {
public:
    using Clock = std::chrono::steady_clock;

    // Records one frame that began at `start` and is done now (in a window: presented and the
    // events polled; headless: finished on the GPU).
    void frameDone(Clock::time_point start);
    // Records the scene's GPU pass times where a new frame's have come back (with
    // Scene::setGpuTimingEnabled on; nothing otherwise).
    void gpuTimesIn(const terrain::Scene& scene);
    int frames() const { return int(m_frameMs.size()); }

    // One JSON object on one line: frames, median_ms, p95_ms, backend, renderer, width and height
    // (the default framebuffer's), triangles (terrain and water of the last frame) and terrain
    // (its size, spacing, extent, height range, hole samples, georeference); egl_device on EGL;
    // gpu_ms, the median GPU milliseconds of each pass over the frames whose timer queries came
    // back (after waiting for the last ones), where the driver has them.
    std::string json(const terrain::GlContext& context, terrain::Scene& scene);

private:
    std::vector<double> m_frameMs;
    std::vector<terrain::FrameTimings::Gpu> m_gpu;
};

} // namespace demo
