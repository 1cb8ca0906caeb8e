#pragma once

#include <string_view>
#include <vector>

namespace terrain {

// The window-system layers a GlContext can sit on.
enum class Backend {
    Egl,    // headless; Mesa (llvmpipe or a GPU) via the surfaceless platform, or a GPU device
    OsMesa, // headless pure software rendering
    Glfw,   // a window (needs a display)
};

const char* toString(Backend backend);
// Parses "egl", "osmesa" or "glfw"; throws Error naming the text otherwise.
Backend parseBackend(std::string_view text);
// Back-ends this build of libterrain was compiled with.
std::vector<Backend> compiledBackends();

} // namespace terrain
