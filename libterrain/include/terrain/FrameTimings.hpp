#pragma once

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
};

} // namespace terrain
