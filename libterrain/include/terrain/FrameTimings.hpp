#pragma once

#include <cstdint>

namespace terrain {

// Where a frame's time went, in milliseconds, measured by Scene::render when timing is on
// (Scene::setTimingEnabled). Each pass is bracketed by glFinish, so the figures are GPU + driver
// time on any back-end (llvmpipe included) at the cost of serialising the frame: leave timing off
// for the fastest frames.
struct FrameTimings {
    double shadow = 0.0;     // shadow map (0 on frames where it was not re-rendered)
    double reflection = 0.0; // planar reflection pass
    double terrain = 0.0;    // main-pass terrain
    double water = 0.0;      // main-pass water
    double sky = 0.0;        // sky box
    double particles = 0.0;  // weather billboards
    double post = 0.0;       // tone mapping and FXAA pass (0 without PostDesc::hdr)
    double total = 0.0;      // the whole render() call
    bool shadowRendered = false;

    // GPU time per pass from timer queries (Scene::setGpuTimingEnabled), milliseconds: read
    // without waiting, so they belong to an earlier render() than the figures above, `frame`
    // counting renders with GPU timing on from 1. Drivers without timer queries leave them
    // invalid; glFinish timing still works there.
    struct Gpu {
        double shadow = 0.0;
        double reflection = 0.0;
        double terrain = 0.0;
        double water = 0.0;
        double sky = 0.0;
        double particles = 0.0;
        double post = 0.0;
        double total = 0.0; // the passes' sum
        std::uint64_t frame = 0;
        bool valid = false;
    };
    Gpu gpu;
};

} // namespace terrain
