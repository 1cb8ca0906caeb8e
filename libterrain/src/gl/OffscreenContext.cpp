#include <terrain/Backend.hpp>
#include <terrain/OffscreenContext.hpp>

#include "gl/Gl.hpp"
#include "gl/OffscreenTarget.hpp"

#include <string>

namespace terrain {

struct OffscreenContext::Target {
    gl::OffscreenTarget target;
};

OffscreenContext::OffscreenContext()
    : m_target(std::make_unique<Target>()) {}

OffscreenContext::~OffscreenContext() = default;

void OffscreenContext::createTarget(Extent size) {
    m_target->target = gl::OffscreenTarget(size);
}

void OffscreenContext::destroyTarget() {
    m_target->target.reset();
}

Extent OffscreenContext::framebufferSize() const {
    return m_target->target.size();
}

std::uint32_t OffscreenContext::defaultFramebuffer() const {
    return m_target->target.framebuffer();
}

void OffscreenContext::swapBuffers() {
    glFlush(); // the frame stays in the target; finish() waits for it
}

void OffscreenContext::resize(Extent size) {
    const std::string what = std::string(toString(backend())) + " context resize";
    gl::checkTargetSize(size, what.c_str());
    makeCurrent();
    m_target->target = gl::OffscreenTarget(size);
}

} // namespace terrain
