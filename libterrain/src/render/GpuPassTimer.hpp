#pragma once

#include "gl/Query.hpp"

#include <terrain/FrameTimings.hpp>

#include <array>
#include <cstdint>

namespace terrain::detail {

// The frame's passes, in the order Scene::render runs them.
enum class Pass { Shadow, Reflection, Terrain, Water, Sky, Particles, Post };
inline constexpr int kPassCount = 7;

// GPU time per pass from GL_TIME_ELAPSED queries, without stalling: two sets of queries, one per
// frame in flight. A frame's set is read when the frame after next comes to reuse it, if its
// results are in by then (otherwise that frame's figures are dropped, never waited for); poll()
// reads them sooner where they are ready. Passes never overlap, so one query runs at a time.
class GpuPassTimer {
public:
    // Starts a frame (the first pass's query begins at the first mark()). The context must be
    // current and have timer queries (gl::TimerQuery::available).
    void beginFrame();
    // Ends the running pass's query, if any.
    void endPass();
    // Begins `next`'s query (after endPass: GL_TIME_ELAPSED queries do not nest).
    void beginPass(Pass next);
    // Ends the frame (and its last pass's query, if still running).
    void endFrame();
    // Reads every finished set into latest(); waits for outstanding ones when `wait`.
    void poll(bool wait);
    // The newest frame whose every query came back (valid false before the first).
    const FrameTimings::Gpu& latest() const { return m_latest; }

private:
    struct FrameSet {
        std::array<gl::TimerQuery, kPassCount> queries;
        std::array<bool, kPassCount> used{}; // the pass ran its query in this frame
        std::uint64_t frame = 0;
        bool pending = false; // issued, not read yet
    };
    bool read(FrameSet& set, bool wait);

    std::array<FrameSet, 2> m_sets;
    std::uint64_t m_frame = 0;
    int m_current = 0;
    bool m_running = false;
    FrameTimings::Gpu m_latest;
};

} // namespace terrain::detail
