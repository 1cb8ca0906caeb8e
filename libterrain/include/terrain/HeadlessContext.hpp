#pragma once

#include <terrain/ContextDesc.hpp>
#include <terrain/GlContext.hpp>

#include <memory>

namespace terrain {

// A context without a window: EGL when it works, else OSMesa. The environment variable
// TERRAIN_GL_BACKEND=egl|osmesa forces one. Throws Error listing each back-end tried and why it
// failed.
std::unique_ptr<GlContext> createHeadlessContext(const ContextDesc& desc = {});

// A context on the named back-end (glfw opens a window).
std::unique_ptr<GlContext> createContext(Backend backend, const ContextDesc& desc = {});

} // namespace terrain
