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
    int frames() const { return int(m_frameMs.size()); }

    // One JSON object on one line: frames, median_ms, p95_ms, backend, renderer, width and height
    // (the default framebuffer's), triangles (terrain and water of the last frame) and terrain
    // (its size, spacing, extent, height range, hole samples, georeference).
    std::string json(const terrain::GlContext& context, terrain::Scene& scene) const;

private:
    std::vector<double> m_frameMs;
};

} // namespace demo
