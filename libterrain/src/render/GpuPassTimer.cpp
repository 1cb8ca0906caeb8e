#include "render/GpuPassTimer.hpp"

namespace terrain::detail {

void GpuPassTimer::beginFrame() {
    ++m_frame;
    m_current = int(m_frame % 2);
    FrameSet& set = m_sets[std::size_t(m_current)];
    if (set.pending && !read(set, false)) {
        set.pending = false; // still not back two frames on: dropped rather than waited for
    }
    if (!set.queries[0]) {
        for (gl::TimerQuery& q : set.queries) {
            q = gl::TimerQuery::create();
        }
    }
    set.used.fill(false);
    set.frame = m_frame;
}

void GpuPassTimer::endPass() {
    if (m_running) {
        gl::TimerQuery::end();
        m_running = false;
    }
}

void GpuPassTimer::beginPass(Pass next) {
    endPass();
    FrameSet& set = m_sets[std::size_t(m_current)];
    set.queries[std::size_t(next)].begin();
    set.used[std::size_t(next)] = true;
    m_running = true;
}

void GpuPassTimer::endFrame() {
    endPass();
    m_sets[std::size_t(m_current)].pending = true;
}

void GpuPassTimer::poll(bool wait) {
    // The older set first, so latest() ends on the newest.
    const int older = 1 - m_current;
    for (int i : {older, m_current}) {
        FrameSet& set = m_sets[std::size_t(i)];
        if (set.pending) {
            read(set, wait);
        }
    }
}

bool GpuPassTimer::read(FrameSet& set, bool wait) {
    std::array<double, kPassCount> ms{};
    for (int p = 0; p < kPassCount; ++p) {
        if (!set.used[std::size_t(p)]) {
            continue;
        }
        const auto ns = set.queries[std::size_t(p)].result(wait);
        if (!ns) {
            return false;
        }
        ms[std::size_t(p)] = double(*ns) * 1e-6;
    }
    set.pending = false;
    if (set.frame < m_latest.frame) {
        return true; // a newer frame is already reported
    }
    FrameTimings::Gpu g;
    g.shadow = ms[std::size_t(Pass::Shadow)];
    g.reflection = ms[std::size_t(Pass::Reflection)];
    g.terrain = ms[std::size_t(Pass::Terrain)];
    g.water = ms[std::size_t(Pass::Water)];
    g.sky = ms[std::size_t(Pass::Sky)];
    g.particles = ms[std::size_t(Pass::Particles)];
    g.post = ms[std::size_t(Pass::Post)];
    for (double v : ms) {
        g.total += v;
    }
    g.frame = set.frame;
    g.valid = true;
    m_latest = g;
    return true;
}

} // namespace terrain::detail
