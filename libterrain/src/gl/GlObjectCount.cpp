#include <terrain/GlObjectCount.hpp>

#include "gl/GlHandle.hpp"

#include <atomic>

namespace terrain {
namespace {
std::atomic<std::int64_t> g_liveObjects{0};
}

std::int64_t liveGlObjectCount() {
    return g_liveObjects.load();
}

namespace gl::detail {
void countCreated() {
    g_liveObjects.fetch_add(1, std::memory_order_relaxed);
}
void countDeleted() {
    g_liveObjects.fetch_sub(1, std::memory_order_relaxed);
}
} // namespace gl::detail

} // namespace terrain
